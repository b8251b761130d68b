// Fitting phase of the hybrid Lloyd iteration (paper §3, "New Elements
// Embedding"): every allowed type is fitted to a region, guided by L2, and the
// one of least energy under the chosen metric is kept.
#include <Eigen/Eigenvalues>
#include <algorithm>
#include <limits>

#include <tbb/parallel_for.h>

#include "detail/splitmix.h"
#include "proxies/plane.h"
#include "proxies/proxy_types.h"
#include "vsa/region_fitting.h"
#include "vsa/regions.h"
#include "proxies/metric.h"

namespace hvsa::detail {

bool majority_flip(const VsaState& s, std::span<const int> faces, const Proxy& shape) {
  double agree = 0;
  for (int f : faces) {
    const double a = s.faces.area[f];
    if (a > 0) agree += a * (s.faces.normal[f].dot(normal_at(shape, s.faces.barycenter[f])) >= 0 ? 1 : -1);
  }
  return agree < 0;
}

namespace {

// Part of a region's area that may have changed since its proxy was fitted
// for that proxy to be a candidate start of the refinement.
constexpr double kRefitFraction = 0.05;
// Fits in a row that may skip a costly type that lost before (see fit_region).
constexpr int kCostlySkips = 3;
// A costly fit whose unrefined energy is within this factor of the best
// unrefined fit is refined as well (see fit_region).
constexpr double kCostlyRefineFactor = 10.0;

// Whether the region's normals spread beyond ~2° (λ₁ of Σ|T|nnᵀ / trace).
bool normals_bend(const VsaState& s, std::span<const int> faces) {
  Eigen::Matrix3d c = Eigen::Matrix3d::Zero();
  Eigen::Vector3d mean = Eigen::Vector3d::Zero();
  double area = 0;
  for (int f : faces) {
    const double a = s.faces.area[f];
    mean += a * s.faces.normal[f];
    c += a * s.faces.normal[f] * s.faces.normal[f].transpose();
    area += a;
  }
  if (!(area > 0)) return false;
  mean /= area;
  c = c / area - mean * mean.transpose();
  return c.trace() > 1e-3;
}

double energy_of(const VsaState& s, std::span<const int> faces, const RegionProxy& p) {
  double e = 0;
  for (int f : faces) e += s.error(f, p);
  return e;
}

// Whether candidate `c` (of a type after `best`'s in the table) replaces
// `best`: by Occam's margin (Options::type_margin) when its type generalises
// best's, else by any amount; below `tie` two energies are equal (two exact
// fits: the simpler stays). `area` is the region's.
bool beats(const VsaState& s, const RegionFit& c, const RegionFit& best, double area) {
  const double tie = s.options.metric == Metric::L2 ? 1e-12 * area * area : 1e-12 * area;
  const bool nested = traits(type_of(c.proxy.shape)).generalises & type_bit(type_of(best.proxy.shape));
  return std::max(c.energy, tie) * (1.0 + (nested ? s.options.type_margin : 0.0)) < std::max(best.energy, tie);
}

RegionFit candidate(const VsaState& s, std::span<const int> faces, Proxy shape) {
  RegionProxy p{std::move(shape), false};
  // The base type (the plane) is fitted oriented; the others may need N flipped.
  if (s.options.metric == Metric::L21 && p.shape.index() != 0) p.flip = majority_flip(s, faces, p.shape);
  return {p, energy_of(s, faces, p)};
}

// Levenberg–Marquardt of `best`'s type from `best`, kept when no worse.
void refine_in_place(const VsaState& s, std::span<const int> faces, const ProxyTypeTraits& type,
                     const FitOptions& fit, RegionFit& best) {
  if (!type.refine) return;
  if (auto shape = type.refine({s.faces, s.least_curvature}, faces, best.proxy.shape, fit)) {
    RegionFit refined = candidate(s, faces, std::move(*shape));
    if (refined.energy <= best.energy) best = std::move(refined);
  }
}

// Share of a region's area that a simpler proxy fits worst and that the
// stray test below leaves out.
constexpr double kStrayShare = 0.1;

// Whether `grown`, a type grown from `simpler`, still wins by the margin
// without the tenth of the area that `simpler` fits worst, `simpler`
// refitted to the rest: it must win on the region's body, not by taking a
// few stray faces. (On the filleted boss, a blend whose path bent to take a
// row of 27 fillet faces beside the boss's 900 cylinder faces beat the
// cylinder by far, the cylinder being pulled by them; a cylinder bent into a
// torus misses the whole band.)
bool wins_without_strays(const VsaState& s, std::span<const int> faces, const RegionFit& grown,
                         const RegionFit& simpler) {
  std::vector<std::pair<double, int>> by_density;
  by_density.reserve(faces.size());
  double area = 0;
  for (int f : faces) {
    const double a = s.faces.area[f];
    area += a;
    by_density.emplace_back(a > 0 ? s.error(f, simpler.proxy) / a : 0.0, f);
  }
  std::sort(by_density.begin(), by_density.end(),
            [](const auto& x, const auto& y) { return x.first > y.first || (x.first == y.first && x.second < y.second); });
  std::vector<int> body;
  double left_out = 0;
  for (const auto& [density, f] : by_density) {
    if (density > 0 && left_out + s.faces.area[f] <= kStrayShare * area) {
      left_out += s.faces.area[f];
      continue;
    }
    body.push_back(f);
  }
  std::sort(body.begin(), body.end());
  const RegionFit refit = refit_keeping_type(s, body, plane_moments(s.faces, body), simpler.proxy);
  const RegionFit on_body{grown.proxy, energy_of(s, body, grown.proxy)};
  return beats(s, on_body, refit, area - left_out);
}

}  // namespace

RegionFit fit_region(const VsaState& s, std::span<const int> faces, const PlaneMoments& moments,
                     bool refine, const RegionProxy* previous) {
  const ProxyTypeTraits& base = proxy_types()[0];
  RegionFit best{{fit_plane(moments, s.options.metric), false}, std::numeric_limits<double>::infinity()};
  if (s.allowed[base.type] || !s.allowed.beyond_base()) best.energy = energy_of(s, faces, best.proxy);
  FitOptions quick = s.options.fit;
  quick.refine = false;
  const FitInput in{s.faces, s.least_curvature};
  // Candidates in the table's order of simplicity; a later type must be
  // strictly better. A costly type needs bent normals: a flat region
  // (normals within about 2° of each other) is left to the plane without the
  // costly fit. A region whose costly fit lost (or failed) when it had
  // nearly the same faces is not tried again, up to kCostlySkips fits in a
  // row (it may drift away).
  bool costly_lost = false;
  int costly_skips = 0;
  std::optional<RegionFit> runner_up;  // a costly fit that lost before refinement, but not by far
  for (const ProxyTypeTraits& t : proxy_types()) {
    if (!t.fit || !s.allowed[t.type]) continue;
    if (!t.costly) {
      if (auto shape = t.fit(in, faces, quick)) {
        RegionFit c = candidate(s, faces, std::move(*shape));
        if (beats(s, c, best, moments.area)) best = std::move(c);
      }
      continue;
    }
    if (!refine || !normals_bend(s, faces)) continue;
    costly_lost = true;
    if (previous && previous->costly_lost && previous->costly_skips < kCostlySkips) {
      costly_skips = previous->costly_skips + 1;
      continue;
    }
    if (auto shape = t.fit(in, faces, quick)) {
      RegionFit c = candidate(s, faces, std::move(*shape));
      if (beats(s, c, best, moments.area)) best = std::move(c), costly_lost = false;
      else if (c.energy < kCostlyRefineFactor * best.energy) runner_up = std::move(c);
    }
  }
  // Refine only the winner, from its unrefined fit (the same as fitting it
  // again with refinement) or from the region's previous proxy:
  // Levenberg–Marquardt is the expensive part.
  if (refine && s.options.fit.refine) {
    // The region's previous proxy, when of the winning type, is often the
    // better start (it was refined to nearly the same faces).
    FitOptions fit = s.options.fit;
    const ProxyTypeTraits& winner = traits(type_of(best.proxy.shape));
    if (previous && previous->shape.index() == best.proxy.shape.index() && winner.refine) {
      RegionFit start = candidate(s, faces, previous->shape);
      if (start.energy < best.energy) {
        best = std::move(start);
        // A proxy refined to nearly these faces needs few more steps; the
        // next fit goes on from where this one stops.
        if (winner.warm_start) winner.warm_start(fit);
      }
    }
    refine_in_place(s, faces, winner, fit, best);
    FitOptions runner_fit = s.options.fit;
    // The unrefined blend is a crude start: on exact fillets refinement
    // lowers its energy 5-12 times (the quadratic B-spline path through
    // window centres is only approximate), far more than it lowers a sphere's
    // or a cylinder's, so a blend that lost by less than that is refined too
    // and compared refined against refined.
    if (runner_up) {
      const ProxyTypeTraits& t = traits(type_of(runner_up->proxy.shape));
      if (t.warm_start) t.warm_start(runner_fit);
      if (auto shape = t.refine(in, faces, runner_up->proxy.shape, runner_fit)) {
        RegionFit c = candidate(s, faces, std::move(*shape));
        if (beats(s, c, best, moments.area)) best = std::move(c), costly_lost = false;
      }
    }
    // A type that generalises the refined winner, grown from it (a copy:
    // an earlier grower may replace the winner). Not a costly one: grown at
    // every fit, the blend from a cylinder made the engine 1.1-3x slower on
    // the hybrid bench's rows; it grows once the partition is final
    // (polish_region).
    const ProxyType winner_type = type_of(best.proxy.shape);
    std::optional<Proxy> simpler;
    for (const ProxyTypeTraits& t : proxy_types()) {
      if (!t.grow || t.costly || !s.allowed[t.type] || !(t.grows_from & type_bit(winner_type))) continue;
      if (!simpler) simpler = best.proxy.shape;
      if (auto shape = t.grow(in, faces, *simpler, s.options.fit)) {
        RegionFit c = candidate(s, faces, std::move(*shape));
        if (beats(s, c, best, moments.area)) best = std::move(c);
      }
    }
  }
  if (!std::isfinite(best.energy)) best.energy = energy_of(s, faces, best.proxy);
  best.proxy.costly_lost = costly_lost;
  best.proxy.costly_skips = costly_skips;
  return best;
}

RegionFit refit_keeping_type(const VsaState& s, std::span<const int> faces, const PlaneMoments& moments,
                             const RegionProxy& previous) {
  if (previous.shape.index() == 0) {
    RegionFit plane{{fit_plane(moments, s.options.metric), false}, 0.0};
    plane.energy = energy_of(s, faces, plane.proxy);
    return plane;
  }
  const ProxyTypeTraits& t = traits(type_of(previous.shape));
  RegionFit best = candidate(s, faces, previous.shape);
  if (!s.options.fit.refine) return best;
  FitOptions fit = s.options.fit;
  if (t.warm_start) t.warm_start(fit);  // a start refined to nearly these faces
  refine_in_place(s, faces, t, fit, best);
  return best;
}

RegionFit polish_region(const VsaState& s, std::span<const int> faces, const RegionProxy& proxy) {
  if (!s.options.fit.refine) return {proxy, energy_of(s, faces, proxy)};
  const ProxyTypeTraits& type = traits(type_of(proxy.shape));
  const FitInput in{s.faces, s.least_curvature};
  double l2 = l2_energy(s.faces, faces, proxy.shape);
  std::optional<RegionFit> polished;
  const auto polish = type.polish ? type.polish : type.refine;
  if (type.polished && polish)
    if (auto shape = polish(in, faces, proxy.shape, s.options.fit)) {
      const double e = l2_energy(s.faces, faces, *shape);
      if (e < l2) polished = candidate(s, faces, std::move(*shape)), l2 = e;
    }
  // The metric's energy of the engine's proxy only when the polish is not kept.
  RegionFit best = polished ? std::move(*polished) : RegionFit{proxy, energy_of(s, faces, proxy)};
  // The simplest allowed type that grows from the proxy's, when it is a
  // costly one that fit_region does not grow (the blend from a cylinder,
  // where no torus may be): grown once here, kept when it beats the proxy by
  // Occam's margin under the metric, also without the tenth of the area the
  // proxy fits worst, and lowers the L2 energy. A band bent about a distant
  // axis (fandisk's torus bands, with the default types) so becomes a blend.
  for (const ProxyTypeTraits& t : proxy_types()) {
    if (!t.grow || !s.allowed[t.type] || !(t.grows_from & type_bit(type_of(best.proxy.shape)))) continue;
    if (!t.costly || !normals_bend(s, faces)) break;  // fit_region grew the others
    if (auto shape = t.grow(in, faces, best.proxy.shape, s.options.fit)) {
      RegionFit c = candidate(s, faces, std::move(*shape));
      double area = 0;
      for (int f : faces) area += s.faces.area[f];
      if (beats(s, c, best, area) && l2_energy(s.faces, faces, c.proxy.shape) < l2 && wins_without_strays(s, faces, c, best))
        best = std::move(c);
    }
    break;
  }
  return best;
}

void fit_proxies(VsaState& s) {
  s.face_error_valid = false;
  accumulate_moments(s);
  const int k = s.num_proxies();
  if (!s.allowed.beyond_base()) {  // every proxy is a plane
    for (int i = 0; i < k; ++i) s.proxies[i] = {fit_plane(s.moments[i], s.options.metric), false};
    return;
  }
  std::vector<int> offsets, faces;
  faces_by_region(s, offsets, faces);
  // Order-independent fingerprint of each face set (sum of mixed ids).
  std::vector<std::uint64_t> print(k, 0);
  for (int f = 0; f < s.num_faces(); ++f) {
    print[s.label[f]] += mix64(static_cast<std::uint64_t>(f) + kGoldenGamma);
  }
  std::vector<int> todo;
  std::vector<std::uint64_t> fps(k);
  for (int i = 0; i < k; ++i) {
    fps[i] = print[i] ^ (static_cast<std::uint64_t>(offsets[i + 1] - offsets[i]) << 40) ^ 1u;
    if (s.proxies[i].fitted_to != fps[i]) todo.push_back(i);
  }
  // A region whose faces changed by a small part of its area since its proxy
  // was fitted (boundary faces traded with its neighbours, the usual case in
  // late Lloyd iterations) still compares all types, but when the winner has
  // the type of its proxy, the refinement starts from whichever of the two
  // fits the faces better: the old proxy is usually nearly converged.
  std::vector<double> moved(k, 0.0);
  const bool known = s.fit_label.size() == s.label.size();
  if (known)
    for (int f = 0; f < s.num_faces(); ++f) {
      const int before = s.fit_label[f], now = s.label[f];
      if (before == now) continue;
      moved[now] += s.faces.area[f];
      if (before >= 0 && before < k) moved[before] += s.faces.area[f];
    }
  auto small_change = [&](int i) {
    return known && s.proxies[i].fitted_to != 0 && s.moments[i].area > 0 &&
           moved[i] <= kRefitFraction * s.moments[i].area;
  };
  // Regions are fitted independently (each reads only shared constant data
  // and writes its own proxy), so the result is the same for any number of
  // threads.
  std::vector<RegionProxy> fitted(todo.size());
  tbb::parallel_for(std::size_t(0), todo.size(), [&](std::size_t j) {
    const int i = todo[j];
    const std::span<const int> region(faces.data() + offsets[i], offsets[i + 1] - offsets[i]);
    fitted[j] = s.keep_types ? refit_keeping_type(s, region, s.moments[i], s.proxies[i]).proxy
                             : fit_region(s, region, s.moments[i], true, small_change(i) ? &s.proxies[i] : nullptr).proxy;
  });
  for (std::size_t j = 0; j < todo.size(); ++j) {
    s.proxies[todo[j]] = std::move(fitted[j]);
    s.proxies[todo[j]].fitted_to = fps[todo[j]];
    s.proxies[todo[j]].id = s.next_proxy_id++;
  }
  s.fit_label = s.label;
}

}  // namespace hvsa::detail
