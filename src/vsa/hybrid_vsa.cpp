// The stepwise engine: Lloyd iteration with undo, and teleportation.
#include <algorithm>
#include <cmath>
#include <limits>
#include <string>
#include <unordered_map>

#include <tbb/parallel_for.h>

#include "vsa/vsa_state.h"
#include "hvsa/approximate.h"
#include "mesh/curvature.h"
#include "hvsa/errors.h"

namespace hvsa {

using detail::VsaState;

struct HybridVsa::Impl {
  VsaState s;
  int teleports = 0, teleports_tried = 0;
  std::vector<std::pair<int, int>> rejected;  // merge pairs whose teleport failed
  // Merge costs beyond the planar phase fit the union of two regions; the
  // fit depends only on the two face sets (in this order) and the phase, so
  // it is kept by the regions' fingerprints (RegionProxy::fitted_to): a
  // rejected teleport restores the partition, and most pairs survive a kept
  // one unchanged.
  struct PairHash {
    std::size_t operator()(const std::pair<std::uint64_t, std::uint64_t>& p) const {
      return std::hash<std::uint64_t>()(p.first * 0x9e3779b97f4a7c15ull ^ p.second);
    }
  };
  std::unordered_map<std::pair<std::uint64_t, std::uint64_t>, double, PairHash> merged_fit;

  // What a step or a teleport may have to undo.
  struct Snapshot {
    std::vector<int> label;
    std::vector<detail::RegionProxy> proxies;
    std::vector<double> face_error, region_energy;
    double energy;
  };
  Snapshot snapshot() const { return {s.label, s.proxies, s.face_error, s.region_energy, s.energy}; }
  void restore(Snapshot&& snap) {
    s.label = std::move(snap.label);
    s.proxies = std::move(snap.proxies);
    s.face_error = std::move(snap.face_error);
    s.region_energy = std::move(snap.region_energy);
    s.energy = snap.energy;
    s.fit_label = s.label;  // the snapshot's proxies were fitted to its labels
    s.face_error_valid = true;  // snapshots are taken right after an evaluation
  }
  bool hybrid() const { return s.allowed.sphere || s.allowed.cylinder || s.allowed.blend; }
  double tolerance() const { return hybrid() ? s.options.hybrid_tolerance : s.options.tolerance; }
  int patience() const { return hybrid() ? s.options.hybrid_patience : s.options.patience; }
  int teleport_iterations() const {
    return hybrid() ? s.options.hybrid_teleport_iterations : s.options.teleport_iterations;
  }
  void report(const char* phase) const {
    if (s.options.progress) s.options.progress({phase, s.iterations, s.num_proxies(), s.energy});
  }
  double step() {
    detail::choose_seeds(s, {});
    detail::flood(s);
    detail::fit_proxies(s);
    detail::evaluate_energy(s);
    ++s.iterations;
    return s.energy;
  }
  // Returns whether it converged; records accepted energies when `record`.
  // Flooding is greedy, so a step may raise the energy and a later one lower
  // it again: up to `patience` steps without a new best are tried, then the
  // best partition seen is restored. Only new bests are recorded, so the
  // recorded energies never increase.
  bool converge(int max_iterations, bool record) {
    Snapshot best = snapshot();
    int misses = 0;
    for (int it = 0; it < max_iterations; ++it) {
      step();
      if (s.energy < best.energy) {
        const double gain = best.energy - s.energy;
        const double previous = best.energy;
        best = snapshot();
        misses = 0;
        if (record) s.history.push_back(s.energy);
        report("lloyd");
        if (gain <= tolerance() * previous) return true;
      } else if (++misses > patience()) {
        restore(std::move(best));
        return true;
      }
    }
    if (s.energy > best.energy) restore(std::move(best));
    return false;
  }
};

namespace {
void check_options(const Options& o) {
  if (o.proxies < 1) throw UsageError("k must be at least 1 (got " + std::to_string(o.proxies) + ")");
  if (o.max_iterations < 1)
    throw UsageError("max-iters must be at least 1 (got " + std::to_string(o.max_iterations) + ")");
  if (!(o.tolerance >= 0.0) || !std::isfinite(o.tolerance) || !(o.hybrid_tolerance >= 0.0) ||
      !std::isfinite(o.hybrid_tolerance))
    throw UsageError("tol must be a finite number >= 0");
  if (o.relaxations < 0) throw UsageError("relaxations must be >= 0");
  if (o.teleport_iterations < 1 || o.hybrid_teleport_iterations < 1)
    throw UsageError("teleport iterations must be >= 1");
  if (o.patience < 0 || o.hybrid_patience < 0) throw UsageError("patience must be >= 0");
  if (o.teleport_batch < 0) throw UsageError("teleport batch must be >= 0");
  if (o.curvature_rings < 1) throw UsageError("curvature rings must be >= 1");
  if (!(o.fit.max_radius_ratio > 0) || !std::isfinite(o.fit.max_radius_ratio))
    throw UsageError("max radius ratio must be a finite number > 0");
  if (!(o.fit.max_axis_spread >= 0) || !(o.fit.max_axis_spread <= 1))
    throw UsageError("max axis spread must be in [0, 1]");
}
}  // namespace

HybridVsa::HybridVsa(const Mesh& mesh, const Options& options) : impl_(std::make_unique<Impl>()) {
  check_options(options);
  validate(mesh);
  VsaState& s = impl_->s;
  s.options = options;
  s.random = detail::Random(options.seed);
  s.faces = compute_face_data(mesh);
  s.adjacency = detail::build_face_adjacency(mesh.triangles);
  s.num_components = detail::label_components(s.adjacency, s.component);
  s.component_has_area.assign(s.num_components, 0);
  for (int f = 0; f < s.num_faces(); ++f)
    if (s.faces.area[f] > 0) s.component_has_area[s.component[f]] = 1;
  s.num_area_components =
      static_cast<int>(std::count(s.component_has_area.begin(), s.component_has_area.end(), 1));
  if (s.num_area_components == 0) throw InputError("mesh has zero total area");
  // Input polygons (identity when every input face is a triangle).
  const int nf = s.num_faces();
  s.polygon.resize(nf);
  for (int f = 0; f < nf; ++f) s.polygon[f] = mesh.source_face.empty() ? f : mesh.source_face[f];
  s.num_polygons = mesh.source_face.empty() ? nf : static_cast<int>(mesh.num_input_faces());
  s.polygon_offsets.assign(s.num_polygons + 1, 0);
  for (int p : s.polygon) ++s.polygon_offsets[p + 1];
  for (int p = 0; p < s.num_polygons; ++p) s.polygon_offsets[p + 1] += s.polygon_offsets[p];
  s.polygon_faces.resize(nf);
  {
    std::vector<int> fill(s.polygon_offsets.begin(), s.polygon_offsets.end() - 1);
    for (int f = 0; f < nf; ++f) s.polygon_faces[fill[s.polygon[f]]++] = f;
  }
  for (int p = 0; p < s.num_polygons; ++p)
    if (s.polygon_offsets[p + 1] == s.polygon_offsets[p])
      throw InputError("input face " + std::to_string(p) + " has no triangle");
  if (options.proxies > s.num_polygons)
    throw InputError("k = " + std::to_string(options.proxies) + " exceeds the number of faces (" +
                     std::to_string(s.num_polygons) + ")");
  if (options.proxies < s.num_area_components)
    throw InputError("k = " + std::to_string(options.proxies) + " is less than the number of " +
                     "connected components (" + std::to_string(s.num_area_components) +
                     "): use -k " + std::to_string(s.num_area_components) + " or more");
}

HybridVsa::~HybridVsa() = default;
HybridVsa::HybridVsa(HybridVsa&&) noexcept = default;
HybridVsa& HybridVsa::operator=(HybridVsa&&) noexcept = default;

void HybridVsa::initialize_seeds() {
  VsaState& s = impl_->s;
  switch (s.options.seeding) {
    case Seeding::Hierarchical: detail::seed_hierarchical(s); break;
    case Seeding::Farthest: detail::seed_farthest(s); break;
    case Seeding::Random: detail::seed_random(s); break;
  }
}

double HybridVsa::step() {
  const double e = impl_->step();
  impl_->s.history.push_back(e);
  return e;
}

double HybridVsa::set_phase(int phase) {
  VsaState& s = impl_->s;
  const Primitives& p = s.options.primitives;
  s.allowed.plane = phase == 0 || p.plane;
  s.allowed.sphere = phase >= 1 && p.sphere;
  s.allowed.cylinder = phase >= 1 && p.cylinder;
  s.allowed.blend = phase >= 2 && p.blend;
  if (s.allowed.cylinder && s.least_curvature.empty()) {
    Mesh local;
    local.positions = s.faces.positions;
    local.triangles = s.faces.triangles;
    s.least_curvature.reserve(local.positions.size());
    for (const auto& c : curvature_tensor(local, s.options.curvature_rings))
      s.least_curvature.push_back(c.valid ? c.dir_least : Eigen::Vector3d::Zero());
  }
  impl_->rejected.clear();
  impl_->merged_fit.clear();
  for (auto& proxy : s.proxies) proxy.fitted_to = 0;  // new types: every region is refitted
  const double before = s.energy;
  Impl::Snapshot snap = impl_->snapshot();
  detail::fit_proxies(s);
  detail::evaluate_energy(s);
  // Without planes allowed the refit may cost energy; with them it cannot.
  if (s.allowed.plane && s.energy > before) impl_->restore(std::move(snap));
  return s.energy;
}

bool HybridVsa::run_to_convergence(int max_iterations) {
  return impl_->converge(max_iterations, true);
}

bool HybridVsa::teleport() { return teleport(1) > 0; }

int HybridVsa::teleport(int count) {
  Impl& im = *impl_;
  VsaState& s = im.s;
  const int k = s.num_proxies();
  if (k < 2 || count < 1) return 0;
  detail::accumulate_moments(s);
  const std::vector<int> faces_in = detail::polygons_per_region(s);

  // The `count` worst regions (with at least two faces), worst first.
  std::vector<int> worst;
  for (int i = 0; i < k; ++i)
    if (faces_in[i] >= 2 && s.region_energy[i] > 0) worst.push_back(i);
  const std::size_t n_worst = std::min<std::size_t>(worst.size(), count);
  std::partial_sort(worst.begin(), worst.begin() + n_worst, worst.end(), [&](int a, int b) {
    return s.region_energy[a] > s.region_energy[b] || (s.region_energy[a] == s.region_energy[b] && a < b);
  });
  worst.resize(n_worst);
  if (worst.empty()) return 0;
  std::vector<char> is_worst(k, 0);
  for (int w : worst) is_worst[w] = 1;

  // Adjacent pairs, the worst regions excluded.
  std::vector<std::pair<int, int>> pairs;
  for (int f = 0; f < s.num_faces(); ++f)
    for (int g : s.adjacency.of(f)) {
      const int a = s.label[f], b = s.label[g];
      if (a < b) pairs.emplace_back(a, b);
    }
  std::sort(pairs.begin(), pairs.end());
  pairs.erase(std::unique(pairs.begin(), pairs.end()), pairs.end());
  std::vector<std::pair<int, int>> candidates;
  for (auto [a, b] : pairs) {
    if (is_worst[a] || is_worst[b]) continue;
    if (std::find(im.rejected.begin(), im.rejected.end(), std::make_pair(a, b)) != im.rejected.end())
      continue;
    candidates.emplace_back(a, b);
  }
  // Merge cost: the energy of the union's best fit. Beyond the planar phase
  // that needs a fit of the union (Pratt only, no refinement: it ranks
  // pairs, the teleport itself is then measured).
  const bool hybrid = im.hybrid();
  std::vector<int> offsets, region_faces;
  if (hybrid) detail::faces_by_region(s, offsets, region_faces);
  std::vector<double> merged(candidates.size());
  for (std::size_t j = 0; j < candidates.size(); ++j) {
    const auto [a, b] = candidates[j];
    PlaneMoments m = s.moments[a];
    m += s.moments[b];
    merged[j] = detail::fitted_energy(s, m);
  }
  if (hybrid) {
    // Fits of the unions not known yet, in parallel (each is independent).
    if (im.merged_fit.size() > (std::size_t(1) << 16)) im.merged_fit.clear();
    std::vector<std::size_t> todo;
    for (std::size_t j = 0; j < candidates.size(); ++j) {
      const auto [a, b] = candidates[j];
      const auto it = im.merged_fit.find({s.proxies[a].fitted_to, s.proxies[b].fitted_to});
      if (it != im.merged_fit.end()) merged[j] = std::min(merged[j], it->second);
      else todo.push_back(j);
    }
    std::vector<double> fitted(todo.size());
    tbb::parallel_for(std::size_t(0), todo.size(), [&](std::size_t t) {
      const auto [a, b] = candidates[todo[t]];
      std::vector<int> both(region_faces.begin() + offsets[a], region_faces.begin() + offsets[a + 1]);
      both.insert(both.end(), region_faces.begin() + offsets[b], region_faces.begin() + offsets[b + 1]);
      PlaneMoments m = s.moments[a];
      m += s.moments[b];
      fitted[t] = detail::fit_region(s, both, m, false).energy;
    });
    for (std::size_t t = 0; t < todo.size(); ++t) {
      const auto [a, b] = candidates[todo[t]];
      const std::uint64_t fa = s.proxies[a].fitted_to, fb = s.proxies[b].fitted_to;
      if (fa != 0 && fb != 0) im.merged_fit.emplace(std::make_pair(fa, fb), fitted[t]);
      merged[todo[t]] = std::min(merged[todo[t]], fitted[t]);
    }
  }
  // Cheapest disjoint pairs, matched with the worst regions in order; a
  // merge is used only while it costs less than the region it frees a proxy
  // for holds (else nothing is to win).
  std::vector<std::size_t> order(candidates.size());
  for (std::size_t j = 0; j < order.size(); ++j) order[j] = j;
  // A failed fit may leave a non-finite cost: never a candidate (and never
  // inside the sort, whose order it would break).
  order.erase(std::remove_if(order.begin(), order.end(),
                             [&](std::size_t j) { return !std::isfinite(merged[j]); }),
              order.end());
  auto cost = [&](std::size_t j) {
    return merged[j] - s.region_energy[candidates[j].first] - s.region_energy[candidates[j].second];
  };
  std::stable_sort(order.begin(), order.end(), [&](std::size_t x, std::size_t y) { return cost(x) < cost(y); });
  std::vector<char> used(k, 0);
  struct Move { int keep, freed, worst_face; };
  std::vector<Move> moves;
  for (std::size_t j : order) {
    if (moves.size() == worst.size()) break;
    const auto [a, b] = candidates[j];
    if (used[a] || used[b]) continue;
    if (cost(j) >= s.region_energy[worst[moves.size()]]) break;
    used[a] = used[b] = 1;
    moves.push_back({a, b, -1});
  }
  if (moves.empty()) return 0;
  for (std::size_t m = 0; m < moves.size(); ++m) moves[m].worst_face = detail::worst_face(s, worst[m]);

  im.teleports_tried += static_cast<int>(moves.size());
  Impl::Snapshot before = im.snapshot();
  std::vector<int> into(k);
  for (int i = 0; i < k; ++i) into[i] = i;
  for (const Move& m : moves) into[m.freed] = m.keep;
  for (int& l : s.label) l = into[l];
  s.face_error_valid = false;
  detail::fit_proxies(s);
  std::vector<int> forced(k, -1);
  for (const Move& m : moves) {
    forced[m.freed] = m.worst_face;
    Plane p;
    p.point = s.faces.barycenter[m.worst_face];
    p.normal = s.faces.normal[m.worst_face].squaredNorm() > 0 ? s.faces.normal[m.worst_face]
                                                               : Eigen::Vector3d::UnitZ();
    s.proxies[m.freed] = {p, false};
  }
  detail::choose_seeds(s, forced);
  detail::flood(s);
  detail::fit_proxies(s);
  detail::evaluate_energy(s);
  ++s.iterations;
  im.converge(im.teleport_iterations(), false);
  if (s.energy < before.energy * (1.0 - 1e-12)) {
    im.teleports += static_cast<int>(moves.size());
    s.history.push_back(s.energy);
    im.rejected.clear();
    im.report("teleport");
    return static_cast<int>(moves.size());
  }
  im.restore(std::move(before));
  // A single move that failed is not tried again until something changes.
  if (moves.size() == 1) im.rejected.emplace_back(moves[0].keep, moves[0].freed);
  return 0;
}

int HybridVsa::num_proxies() const { return impl_->s.num_proxies(); }
double HybridVsa::energy() const { return impl_->s.energy; }
const std::vector<int>& HybridVsa::labels() const { return impl_->s.label; }
std::vector<double> HybridVsa::energy_history() const { return impl_->s.history; }
int HybridVsa::iterations() const { return impl_->s.iterations; }

Result HybridVsa::result() const {
  const VsaState& s = impl_->s;
  const int k = s.num_proxies(), nf = s.num_faces();
  // Ids renumbered in order of each region's smallest face: stable, readable.
  std::vector<int> new_id(k, -1);
  int next = 0;
  for (int f = 0; f < nf; ++f)
    if (new_id[s.label[f]] < 0) new_id[s.label[f]] = next++;
  Result r;
  r.labels.resize(nf);
  r.regions.resize(next);
  for (int i = 0; i < k; ++i) {
    if (new_id[i] < 0) continue;
    Region& g = r.regions[new_id[i]];
    g.id = new_id[i];
    g.proxy = translated(s.proxies[i].shape, s.faces.origin);
    g.normal_flipped = s.proxies[i].flip;
    g.energy = s.region_energy[i];
  }
  for (int f = 0; f < nf; ++f) {
    Region& g = r.regions[new_id[s.label[f]]];
    r.labels[f] = g.id;
    g.faces.push_back(f);
    g.area += s.faces.area[f];
  }
  r.energy = s.energy;
  r.energy_history = s.history;
  r.iterations = s.iterations;
  r.teleports = impl_->teleports;
  r.teleports_tried = impl_->teleports_tried;
  r.components = s.num_area_components;
  return r;
}

}  // namespace hvsa
