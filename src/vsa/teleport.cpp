// Teleportation (CSAD04 §3.5): proxies are taken from the cheapest merges of
// two adjacent regions and re-seeded at the worst faces of the worst
// regions; the moves are kept only when the energy falls after a
// re-convergence that judges them together (beyond the planar phase, of the
// regions around them). Beyond the planar phase a freed proxy starts from a
// split of the worst region (split_for_freed), the classic plane start being
// the fallback, and the worst region may be re-split with a neighbour
// (docs/algorithm.md, "Teleportation").
#include <algorithm>
#include <cmath>

#include <tbb/parallel_for.h>

#include "vsa/engine.h"
#include "vsa/flooding.h"
#include "vsa/region_fitting.h"
#include "vsa/regions.h"

namespace hvsa::detail {
namespace {

/// A merge of `freed` into `keep` whose proxy goes to `worst_face`.
struct Move {
  int keep, freed, worst_face;
};

/// The `count` worst regions (with at least two input faces), worst first.
std::vector<int> worst_regions(const VsaState& s, int count) {
  const std::vector<int> faces_in = polygons_per_region(s);
  std::vector<int> worst;
  for (int i = 0; i < s.num_proxies(); ++i)
    if (faces_in[i] >= 2 && s.region_energy[i] > 0) worst.push_back(i);
  const std::size_t n = std::min<std::size_t>(worst.size(), count);
  std::partial_sort(worst.begin(), worst.begin() + n, worst.end(), [&](int a, int b) {
    return s.region_energy[a] > s.region_energy[b] || (s.region_energy[a] == s.region_energy[b] && a < b);
  });
  worst.resize(n);
  return worst;
}

/// Adjacent region pairs (a < b), the worst regions and the pairs whose
/// teleport failed since the last change excluded.
std::vector<std::pair<int, int>> merge_candidates(const Engine& e, const std::vector<int>& worst) {
  const VsaState& s = e.s;
  std::vector<char> is_worst(s.num_proxies(), 0);
  for (int w : worst) is_worst[w] = 1;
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
    // Beyond the planar phase a worst region may lose a neighbour to its own
    // split (split_for_freed): a stray sliver beside a region that covers two
    // patches is the cheapest proxy to free.
    if (e.hybrid() ? is_worst[a] && is_worst[b] : is_worst[a] || is_worst[b]) continue;
    if (std::find(e.rejected.begin(), e.rejected.end(), std::make_pair(a, b)) != e.rejected.end())
      continue;
    candidates.emplace_back(a, b);
  }
  return candidates;
}

/// Energy of each candidate union's best fit. Beyond the planar phase that
/// needs a fit of the union (unrefined: it ranks pairs, the teleport itself
/// is then measured), remembered by the two regions' fingerprints.
std::vector<double> merged_energies(Engine& e, const std::vector<std::pair<int, int>>& candidates) {
  VsaState& s = e.s;
  std::vector<double> merged(candidates.size());
  for (std::size_t j = 0; j < candidates.size(); ++j) {
    const auto [a, b] = candidates[j];
    PlaneMoments m = s.moments[a];
    m += s.moments[b];
    merged[j] = fitted_energy(s, m);
  }
  if (!e.hybrid()) return merged;
  std::vector<int> offsets, region_faces;
  faces_by_region(s, offsets, region_faces);
  if (e.merged_fit.size() > (std::size_t(1) << 16)) e.merged_fit.clear();
  std::vector<std::size_t> todo;
  for (std::size_t j = 0; j < candidates.size(); ++j) {
    const auto [a, b] = candidates[j];
    const auto it = e.merged_fit.find({s.proxies[a].fitted_to, s.proxies[b].fitted_to});
    if (it != e.merged_fit.end()) merged[j] = std::min(merged[j], it->second);
    else todo.push_back(j);
  }
  // Each union is fitted independently: the same result on any thread count.
  std::vector<double> fitted(todo.size());
  tbb::parallel_for(std::size_t(0), todo.size(), [&](std::size_t t) {
    const auto [a, b] = candidates[todo[t]];
    std::vector<int> both(region_faces.begin() + offsets[a], region_faces.begin() + offsets[a + 1]);
    both.insert(both.end(), region_faces.begin() + offsets[b], region_faces.begin() + offsets[b + 1]);
    PlaneMoments m = s.moments[a];
    m += s.moments[b];
    fitted[t] = fit_region(s, both, m, false).energy;
  });
  for (std::size_t t = 0; t < todo.size(); ++t) {
    const auto [a, b] = candidates[todo[t]];
    const std::uint64_t fa = s.proxies[a].fitted_to, fb = s.proxies[b].fitted_to;
    if (fa != 0 && fb != 0) e.merged_fit.emplace(std::make_pair(fa, fb), fitted[t]);
    merged[todo[t]] = std::min(merged[todo[t]], fitted[t]);
  }
  return merged;
}

/// Cheapest disjoint merges, matched with the worst regions in order; a
/// merge is used only while it costs less than the region it frees a proxy
/// for holds (else nothing is to win).
std::vector<Move> plan_moves(const VsaState& s, const std::vector<std::pair<int, int>>& candidates,
                             const std::vector<double>& merged, const std::vector<int>& worst, bool hybrid) {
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
  std::vector<char> used(s.num_proxies(), 0), is_worst(s.num_proxies(), 0);
  for (int w : worst) is_worst[w] = 1;
  std::vector<Move> moves;
  for (std::size_t j : order) {
    if (moves.size() == worst.size()) break;
    const auto [a, b] = candidates[j];
    if (used[a] || used[b] || is_worst[a] || is_worst[b]) continue;
    if (cost(j) >= s.region_energy[worst[moves.size()]]) break;
    used[a] = used[b] = 1;
    moves.push_back({a, b, -1});
  }
  // Beyond the planar phase, when no merge elsewhere pays: a merge of the
  // worst region with a neighbour, a re-split of the two (split_for_freed),
  // whose gain the merge cost does not bound (the convergence judges it).
  if (moves.empty() && hybrid)
    for (std::size_t j : order) {
      const auto [a, b] = candidates[j];
      if (a == worst[0] || b == worst[0]) {
        moves.push_back({a, b, -1});
        break;
      }
    }
  for (std::size_t m = 0; m < moves.size(); ++m) moves[m].worst_face = worst_face(s, worst[m]);
  return moves;
}

/// Beyond the planar phase, a freed proxy seeded as the plane of one face
/// floods only the faces near that plane: on a region that one flexible
/// proxy stretches over two patches (a torus over a bore and its chamfer),
/// it stays a few faces wide and the teleport fails. So the region holding
/// the worst face is split in two first: a proxy fitted to the faces around
/// the worst face against the region's own, its faces shared by the lesser
/// error and both refitted, a few times (2-means within the region). The
/// freed proxy starts from the first, its faces labelled with it. Returns
/// false (nothing changed) when the split leaves a side empty.
bool split_for_freed(VsaState& s, int freed, int worst_face) {
  constexpr int kRounds = 3;
  const int region = s.label[worst_face];
  std::vector<int> faces;
  for (int f = 0; f < s.num_faces(); ++f)
    if (s.label[f] == region) faces.push_back(f);
  if (faces.size() < 8) return false;
  // The faces around the worst one, breadth first, a tenth of the region.
  const std::size_t want = std::max<std::size_t>(6, faces.size() / 10);
  const std::vector<int> near = grow_patch(s, worst_face, want, [&](int g) { return s.label[g] == region; });
  RegionProxy a = fit_region(s, near, plane_moments(s.faces, near), false).proxy;
  RegionProxy b = s.proxies[region];
  std::vector<int> side_a, side_b;
  for (int round = 0; round < kRounds; ++round) {
    side_a.clear();
    side_b.clear();
    // By input polygon: a polygon's triangles stay together (flooding and
    // seeding rely on it).
    for (int f : faces) {
      const auto siblings = s.siblings(f);
      if (siblings.size() == 1) {
        (s.error(f, a) < s.error(f, b) ? side_a : side_b).push_back(f);
        continue;
      }
      bool first = true;  // the polygon is decided at its first face in the region
      for (int u : siblings) first = first && !(u < f && s.label[u] == region);
      if (!first) continue;
      double ea = 0, eb = 0;
      for (int u : siblings) ea += s.error(u, a), eb += s.error(u, b);
      for (int u : siblings)
        if (s.label[u] == region) (ea < eb ? side_a : side_b).push_back(u);
    }
    if (side_a.empty() || side_b.empty()) return false;
    a = fit_region(s, side_a, plane_moments(s.faces, side_a), false).proxy;
    b = fit_region(s, side_b, plane_moments(s.faces, side_b), false).proxy;
  }
  a.fitted_to = b.fitted_to = 0;
  a.id = b.id = 0;  // not in the error cache
  s.proxies[freed] = a;
  s.proxies[region] = b;
  for (int f : side_a) s.label[f] = freed;
  s.face_error_valid = false;
  return true;
}

/// The regions a teleport's judge re-converges (Engine::judging): those of
/// the moves (the pair merged, the region of the worst face) and every
/// region next to one of them, in the partition before the moves.
std::vector<char> neighbourhood(const VsaState& s, const std::vector<Move>& moves) {
  std::vector<char> core(s.num_proxies(), 0);
  for (const Move& m : moves) core[m.keep] = core[m.freed] = core[s.label[m.worst_face]] = 1;
  std::vector<char> near = core;
  for (int f = 0; f < s.num_faces(); ++f)
    if (core[s.label[f]])
      for (int g : s.adjacency.of(f)) near[s.label[g]] = 1;
  return near;
}

/// Beyond this share of the area, a teleport's neighbourhood is judged by a
/// whole-mesh re-convergence: it would save little, and at small k a
/// teleport may reshape the whole partition (the ABC nut at k = 10, 15
/// patches: a local judge there gave 1.2-3.4x the energy).
constexpr double kLocalShare = 0.5;

/// The part of the surface's area in the regions `local` marks.
double local_share(const VsaState& s, const std::vector<char>& local) {
  double in = 0, all = 0;
  for (int f = 0; f < s.num_faces(); ++f) {
    all += s.faces.area[f];
    if (local[s.label[f]]) in += s.faces.area[f];
  }
  return all > 0 ? in / all : 1.0;
}

/// Merges, re-seeds each freed proxy (as the plane of its worst face, or
/// with `split` from a split of the worst face's region), and runs one Lloyd
/// iteration from there: over the regions `local` marks when
/// `judge_locally`, else over the whole mesh. Returns whether a split was
/// used.
bool apply_moves(VsaState& s, const std::vector<Move>& moves, bool split, bool judge_locally,
                 const std::vector<char>& local) {
  const int k = s.num_proxies();
  std::vector<int> into(k);
  for (int i = 0; i < k; ++i) into[i] = i;
  for (const Move& m : moves) into[m.freed] = m.keep;
  for (int& l : s.label) l = into[l];
  s.face_error_valid = false;
  fit_proxies(s);
  std::vector<int> forced(k, -1);
  bool used_split = false;
  for (const Move& m : moves) {
    if (split && split_for_freed(s, m.freed, m.worst_face)) {
      used_split = true;
      continue;
    }
    forced[m.freed] = m.worst_face;
    s.proxies[m.freed] = {plane_through_face(s.faces, m.worst_face), false};
  }
  if (!judge_locally) {
    choose_seeds(s, forced);
    flood(s);
  } else {
    choose_seeds(s, forced, local);
    std::vector<int> faces;
    faces_of_marked(s, local, faces);
    flood_within(s, faces);
  }
  fit_proxies(s);
  evaluate_energy(s);
  ++s.iterations;
  return used_split;
}

}  // namespace

int teleport(Engine& e, int count) {
  VsaState& s = e.s;
  if (s.num_proxies() < 2 || count < 1) return 0;
  accumulate_moments(s);
  const std::vector<int> worst = worst_regions(s, count);
  if (worst.empty()) return 0;
  // The worst region is fitted exactly (below the tie of fit_region's
  // ranking): every region is, and no teleport can lower the energy.
  const double a = s.moments[worst[0]].area;
  if (s.region_energy[worst[0]] <= (s.options.metric == Metric::L2 ? 1e-12 * a * a : 1e-12 * a)) return 0;
  const std::vector<std::pair<int, int>> candidates = merge_candidates(e, worst);
  const std::vector<double> merged = merged_energies(e, candidates);
  const std::vector<Move> moves = plan_moves(s, candidates, merged, worst, e.hybrid() && !e.resplit_failed);
  if (moves.empty()) return 0;

  e.teleports_tried += static_cast<int>(moves.size());
  // Beyond the planar phase the freed proxies start from splits first; when
  // that fails, from the planes of the worst faces (CSAD04's start), which
  // wins on other parts (a plane through a fillet's worst face on
  // anchor_dense). Beyond the planar phase each start is judged by a local
  // re-convergence of the regions around the moves (Engine::judging;
  // docs/algorithm.md, "Teleportation").
  std::vector<char> local;
  bool judge_locally = false;
  if (e.hybrid()) {
    local = neighbourhood(s, moves);
    judge_locally = local_share(s, local) <= kLocalShare;
  }
  if (!judge_locally) local.assign(s.num_proxies(), 1);
  for (bool split : {e.hybrid(), false}) {
    Engine::Snapshot before = e.snapshot();
    const bool used_split = apply_moves(s, moves, split, judge_locally, local);
    // A whole-mesh judge of a split start stops after half the iterations
    // (its cost); a local one is cheap.
    const int iterations = used_split && !judge_locally ? std::max(1, e.convergence().teleport_iterations / 2)
                                                         : e.convergence().teleport_iterations;
    e.local = local;
    e.judging = judge_locally;
    const bool lower = e.converge_below(iterations, before.energy * (1.0 - 1e-12));
    e.judging = false;
    if (lower) {
      e.teleports += static_cast<int>(moves.size());
      s.history.push_back(s.energy);
      e.rejected.clear();
      e.resplit_failed = false;
      e.report("teleport");
      return static_cast<int>(moves.size());
    }
    e.restore(std::move(before));
    if (!used_split) break;  // the plane start was just tried
  }
  // A single move that failed is not tried again until something changes.
  if (moves.size() == 1) e.rejected.emplace_back(moves[0].keep, moves[0].freed);
  if (moves.size() == 1 && (moves[0].keep == worst[0] || moves[0].freed == worst[0])) e.resplit_failed = true;
  return 0;
}

}  // namespace hvsa::detail
