// Automatic k (approximate_to_tolerance): grow one engine by splitting the
// regions that miss the tolerance, bisect back from the last miss, merge
// while the tolerance holds, and confirm the pick by the full measurement.
// Each candidate is measured fast (fewer area samples); only the pick is
// measured in full, and a pick the full measurement rejects is grown again.
#include "hvsa/tolerance.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <limits>
#include <optional>
#include <stdexcept>
#include <tuple>

#include "hvsa/errors.h"
#include "hvsa/projection.h"
#include "measure/displaced_hausdorff.h"
#include "vsa/pipeline.h"

namespace hvsa {

int parameter_count(const Proxy& proxy) {
  switch (type_of(proxy)) {
    case ProxyType::Plane: return 3;
    case ProxyType::Sphere: return 4;
    case ProxyType::Cylinder: return 5;
    case ProxyType::Cone: return 6;
    case ProxyType::Torus: return 7;
    case ProxyType::Blend: return 3 * static_cast<int>(std::get<Blend>(proxy).control.size()) + 1;
  }
  return 0;
}

void validate(const ToleranceOptions& o) {
  if (!(o.tolerance > 0) || !std::isfinite(o.tolerance))
    throw UsageError("--tolerance must be a finite number > 0 (got " + std::to_string(o.tolerance) + ")");
  if (o.max_proxies < 1) throw UsageError("--max-proxies must be at least 1 (got " + std::to_string(o.max_proxies) + ")");
  if (!(o.growth > 0) || !std::isfinite(o.growth)) throw UsageError("tolerance growth must be > 0");
  if (o.merge_attempts < 0) throw UsageError("tolerance merge attempts must be >= 0");
  if (o.start < 1) throw UsageError("tolerance start must be >= 1");
}

namespace {

using Clock = std::chrono::steady_clock;

// One measured partition of the search.
struct Candidate {
  HybridVsa vsa;
  Result result;
  double error = std::numeric_limits<double>::infinity();  // relative, by the measure
  bool full = false;
  DistanceReport distance;  // the last measurement
  // Per engine region id (HybridVsa::labels): what it holds of the error,
  // from the vertex displacements of the projection (Hausdorff: the largest,
  // relative; RMS: the area-weighted sum of squares), to rank splits.
  std::vector<double> region_error;
  int k() const { return vsa.num_proxies(); }
};

class Search {
 public:
  Search(const Mesh& mesh, const Options& options, const ToleranceOptions& t)
      : mesh_(mesh), options_(options), t_(t), start_(Clock::now()), hausdorff_(mesh),
        diagonal_(bounding_box_diagonal(mesh)) {
    area_.resize(mesh.num_faces());
    for (std::size_t f = 0; f < mesh.num_faces(); ++f) {
      const auto& v = mesh.triangles[f];
      area_[f] = 0.5 * (mesh.positions[v[1]] - mesh.positions[v[0]])
                           .cross(mesh.positions[v[2]] - mesh.positions[v[0]])
                           .norm();
    }
    hybrid_ = (options.primitives.types & ~1u) != 0;
    build_edges();
  }

  ToleranceResult run();

 private:
  double since_start() const { return std::chrono::duration<double>(Clock::now() - start_).count(); }
  bool met(const Candidate& c) const { return c.error <= t_.tolerance; }

  void log(ToleranceResult& out, const char* action, const Candidate& c) {
    out.log.push_back({action, c.k(), c.error, met(c), c.full, since_start()});
    if (t_.progress) t_.progress(out.log.back());
  }

  // Fast (or, with `full`, the full) measurement of c's projection, and the
  // per-region ranks.
  DistanceReport measure(Candidate& c, bool full) {
    c.result = c.vsa.polished_result();
    const Mesh projected = project_vertices(mesh_, c.result);
    DistanceReport report;
    if (!full && t_.measure == ToleranceMeasure::Hausdorff) {
      // Vertices and edge midpoints only, with few queries (the same max).
      report.hausdorff = hausdorff_(projected);
      report.diagonal = diagonal_;
    } else {
      DistanceOptions d = t_.distance;
      d.progress = nullptr;
      if (!full) d.samples = t_.fast_samples;
      report = measure_distance(mesh_, projected, d);
    }
    c.error = (t_.measure == ToleranceMeasure::Hausdorff ? report.hausdorff : report.rms) / report.diagonal;
    c.full = full;
    c.distance = report;
    std::vector<double> moved(mesh_.positions.size());
    for (std::size_t v = 0; v < moved.size(); ++v) moved[v] = (projected.positions[v] - mesh_.positions[v]).norm();
    c.region_error.assign(c.k(), 0.0);
    const std::vector<int>& label = c.vsa.labels();
    for (std::size_t f = 0; f < mesh_.num_faces(); ++f) {
      const auto& v = mesh_.triangles[f];
      double& e = c.region_error[label[f]];
      if (t_.measure == ToleranceMeasure::Hausdorff)
        e = std::max({e, moved[v[0]] / report.diagonal, moved[v[1]] / report.diagonal, moved[v[2]] / report.diagonal});
      else
        e += area_[f] * (moved[v[0]] * moved[v[0]] + moved[v[1]] * moved[v[1]] + moved[v[2]] * moved[v[2]]) / 3;
    }
    return report;
  }

  // Converges after a change, with teleports for the proxies moved.
  void settle(HybridVsa& vsa, int attempts) {
    detail::converge_and_teleport(vsa, options_, hybrid_, attempts, progress_);
  }

  // Splits in two up to `count` regions of `from`, worst first (with
  // `over_only` under the Hausdorff measure only those above the tolerance,
  // at least one), and settles. Empty when no region can be split.
  std::optional<Candidate> grow(const Candidate& from, int count, bool over_only) {
    std::vector<int> order(from.k());
    for (int i = 0; i < from.k(); ++i) order[i] = i;
    std::stable_sort(order.begin(), order.end(),
                     [&](int a, int b) { return from.region_error[a] > from.region_error[b]; });
    Candidate c{from.vsa, {}, 0, false, {}, {}};
    int added = 0;
    for (int id : order) {
      if (added >= count) break;
      if (added > 0 && over_only && t_.measure == ToleranceMeasure::Hausdorff && from.region_error[id] <= t_.tolerance)
        break;
      try {
        c.vsa.split(id, 2);  // earlier ids stay: a split appends its new one
        ++added;
      } catch (const std::invalid_argument&) {
        // a region of one face
      }
    }
    if (added == 0) return std::nullopt;
    // No teleports: the splits already put the new proxies where the
    // measured error is, and teleports (moves by energy, not by that error)
    // took 80 % of the search on cheese and raised the pick on
    // mech-holes-shark at T = 0.01 (59 against 52 without).
    settle(c.vsa, 0);
    measure(c, false);
    return c;
  }

  // The adjacent region pairs of c, by the error the two hold together.
  std::vector<std::pair<int, int>> merge_order(const Candidate& c) const {
    const std::vector<int>& label = c.vsa.labels();
    std::vector<std::pair<int, int>> pairs;
    for (std::size_t i = 0; i + 1 < edges_.size(); ++i)
      if (std::get<0>(edges_[i]) == std::get<0>(edges_[i + 1]) && std::get<1>(edges_[i]) == std::get<1>(edges_[i + 1])) {
        const int a = label[std::get<2>(edges_[i])], b = label[std::get<2>(edges_[i + 1])];
        if (a != b) pairs.emplace_back(std::min(a, b), std::max(a, b));
      }
    std::sort(pairs.begin(), pairs.end());
    pairs.erase(std::unique(pairs.begin(), pairs.end()), pairs.end());
    std::stable_sort(pairs.begin(), pairs.end(), [&](auto x, auto y) {
      return c.region_error[x.first] + c.region_error[x.second] < c.region_error[y.first] + c.region_error[y.second];
    });
    return pairs;
  }

  // Edges as (smaller vertex, larger vertex, face), sorted: the faces of an
  // edge are neighbours in the list.
  void build_edges() {
    for (std::size_t f = 0; f < mesh_.num_faces(); ++f)
      for (int j = 0; j < 3; ++j) {
        const int u = mesh_.triangles[f][j], v = mesh_.triangles[f][(j + 1) % 3];
        if (u != v) edges_.emplace_back(std::min(u, v), std::max(u, v), int(f));
      }
    std::sort(edges_.begin(), edges_.end());
  }

  const Mesh& mesh_;
  const Options& options_;
  const ToleranceOptions& t_;
  Clock::time_point start_;
  std::vector<double> area_;
  std::vector<std::tuple<int, int, int>> edges_;
  bool hybrid_ = false;
  detail::PipelineProgress progress_;
  detail::DisplacedHausdorff hausdorff_;  // the fast measure (Hausdorff)
  double diagonal_;
};

ToleranceResult Search::run() {
  ToleranceResult out;
  const int components = count_components(mesh_);
  const int cap = std::max(components, std::min<int>(t_.max_proxies, int(mesh_.num_input_faces())));
  Options o = options_;
  o.proxies = std::clamp(std::max(t_.start, components), 1, cap);
  // No teleports at the start: each growth places proxies where the error
  // is, and at a small k a teleport judges a few huge regions (on fandisk at
  // k = 4 they took 90 % of the start).
  o.max_teleports = 0;
  const auto t0 = Clock::now();
  Candidate cur{HybridVsa(mesh_, detail::with_stage_progress(o, progress_)), {}, 0, false, {}, {}};
  const double setup = std::chrono::duration<double>(Clock::now() - t0).count();
  // Unpolished: measure() polishes the partition it measures.
  const Result first = detail::run_pipeline(cur.vsa, o, progress_, setup, /*polish=*/false);
  const int iterations0 = cur.vsa.iterations();
  measure(cur, false);
  log(out, "start", cur);

  Candidate best_miss = cur;  // the smallest error seen, for a cap reached
  std::optional<Candidate> lo;  // the last miss below the pick
  // Merges go no lower: above the last pick the full measurement rejected
  // (else they would come back to it, and the search would cycle).
  int floor_k = components;
  for (;;) {
    // Only the regions over the tolerance are split while that pays; when a
    // step gained less than 1 % of the error (the worst place lies between
    // regions that each fit well, on fandisk's fillets with planes), the
    // worst growth·k are split (the bisection then takes back the excess).
    bool stalled = false;
    while (!met(cur) && cur.k() < cap) {
      const int step = std::min(cap - cur.k(), std::max(1, int(std::ceil(t_.growth * cur.k()))));
      std::optional<Candidate> next = grow(cur, step, !stalled);
      if (!next) break;
      stalled = next->error > 0.99 * cur.error;
      lo = std::move(cur);
      cur = std::move(*next);
      log(out, "grow", cur);
      if (cur.error < best_miss.error) best_miss = cur;
    }
    if (!met(cur)) break;
    // Bisection between the last miss and the first hit.
    Candidate hi = std::move(cur);
    while (lo && hi.k() - lo->k() > std::max(1, lo->k() / 10)) {
      std::optional<Candidate> mid = grow(*lo, (hi.k() - lo->k()) / 2, false);
      if (!mid || mid->k() >= hi.k()) break;
      log(out, "bisect", *mid);
      if (met(*mid)) hi = std::move(*mid);
      else lo = std::move(*mid);
    }
    // Merges from the pick while the tolerance holds, in batches of disjoint
    // pairs (k/20 at first, halved when a batch misses; one at a time they
    // took 44 steps on mech-holes-shark); the last failure counts only at
    // one pair (once when the bisection just tried one proxy fewer).
    const int attempts = lo && lo->k() + 1 == hi.k() ? std::min(1, t_.merge_attempts) : t_.merge_attempts;
    int batch = std::max(1, hi.k() / 20);
    for (int failures = 0; failures < attempts && hi.k() > floor_k;) {
      const auto pairs = merge_order(hi);
      if (pairs.empty()) break;
      Candidate c{hi.vsa, {}, 0, false, {}, {}};
      std::vector<char> used(hi.k(), 0);
      std::vector<int> id(hi.k());  // engine id now of each id of hi
      for (int i = 0; i < hi.k(); ++i) id[i] = i;
      int merged = 0;
      const std::size_t start_pair = batch == 1 ? std::min<std::size_t>(failures, pairs.size() - 1) : 0;
      for (std::size_t j = start_pair; j < pairs.size() && merged < batch && c.k() > floor_k; ++j) {
        const auto [a, b] = pairs[j];
        if (used[a] || used[b]) continue;
        used[a] = used[b] = 1;
        const int x = id[a], y = id[b], keep = std::min(x, y), gone = std::max(x, y);
        c.vsa.merge(x, y);
        for (int& v : id) v = v == gone ? keep : v > gone ? v - 1 : v;
        ++merged;
      }
      settle(c.vsa, merged);
      measure(c, false);
      log(out, "merge", c);
      if (met(c)) hi = std::move(c), failures = 0;
      else if (batch > 1) batch /= 2;
      else ++failures;
    }
    measure(hi, true);
    log(out, "confirm", hi);
    if (met(hi)) {
      cur = std::move(hi);
      break;
    }
    // The fast measurement was too kind: grow on from the pick, and keep
    // every later pick above it.
    if (hi.error < best_miss.error) best_miss = hi;
    floor_k = hi.k() + 1;
    cur = std::move(hi);
    lo.reset();
    if (cur.k() >= cap) break;
  }
  if (!met(cur)) {
    cur = std::move(best_miss);
    if (!cur.full) {
      measure(cur, true);
      log(out, "confirm", cur);
    }
  }
  out.met = met(cur);
  out.distance = cur.distance;
  out.error = cur.error;
  out.result = std::move(cur.result);
  out.result.phases = first.phases;
  out.result.converged = first.converged;
  out.result.timings = first.timings;
  const Result& r = out.result;
  out.result.phases.push_back({"tolerance search", r.iterations - iterations0, r.teleports - first.teleports,
                               r.partition_energy, since_start() - first.timings.setup - first.timings.seeding -
                                             first.timings.lloyd - first.timings.teleport});
  return out;
}

}  // namespace

ToleranceResult approximate_to_tolerance(const Mesh& mesh, const Options& options, const ToleranceOptions& tolerance) {
  validate(options);
  validate(tolerance);
  validate(mesh);
  return Search(mesh, options, tolerance).run();
}

}  // namespace hvsa
