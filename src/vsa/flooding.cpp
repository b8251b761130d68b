// Flooding (CSAD04 §3.3): seeds, then a single priority queue.
#include <algorithm>
#include <cstdint>
#include <limits>

#include "vsa/flooding.h"
#include "proxies/metric.h"
#include "proxies/plane.h"

namespace hvsa::detail {

void choose_seeds(VsaState& s, const std::vector<int>& forced, const std::vector<char>& active) {
  const int k = s.num_proxies(), nf = s.num_faces();
  s.seeds.assign(k, -1);
  std::vector<char> claimed(nf, 0);
  // Flooding gives a polygon to the first seed in it: two seeds in one input
  // polygon would leave the later region empty. taken[p] marks polygons
  // that hold a seed; a seed that meets one is chosen again below.
  std::vector<char> taken(s.num_polygons, 0);
  std::vector<int> again;
  auto is_forced = [&](int i) { return i < static_cast<int>(forced.size()) && forced[i] >= 0; };
  auto on = [&](int i) { return active.empty() || (i >= 0 && i < static_cast<int>(active.size()) && active[i]); };
  for (int i = 0; i < k; ++i)
    if (is_forced(i)) {
      if (taken[s.polygon[forced[i]]]) {
        again.push_back(i);
        continue;
      }
      s.seeds[i] = forced[i];
      taken[s.polygon[forced[i]]] = 1;
      for (int u : s.siblings(forced[i])) claimed[u] = 1;  // the whole input polygon
    }
  // Best face by error density, preferring faces with area (a zero-area face
  // has zero error against anything and says nothing about the fit).
  std::vector<double> best(k, std::numeric_limits<double>::infinity());
  std::vector<char> best_has_area(k, 0);
  // face_error holds the error against the current proxies when they were
  // evaluated last (always, after a fit); otherwise compute it.
  auto error_of = [&](int f, int i) { return s.face_error_valid && s.label[f] == i ? s.face_error[f] : s.error(f, s.proxies[i]); };
  auto consider = [&](int f, int i) {
    const double a = s.faces.area[f];
    const bool has_area = a > 0.0;
    if (best_has_area[i] && !has_area) return;
    const double density = has_area ? error_of(f, i) / a : 0.0;
    if ((has_area && !best_has_area[i]) || density < best[i]) {
      best[i] = density;
      best_has_area[i] = has_area;
      s.seeds[i] = f;
    }
  };
  for (int f = 0; f < nf; ++f) {
    const int i = s.label[f];
    if (i < 0 || i >= k || claimed[f] || is_forced(i) || !on(i)) continue;
    consider(f, i);
  }
  for (int i = 0; i < k; ++i) {
    if (!on(i)) continue;
    if (is_forced(i) || s.seeds[i] < 0) {
      if (!is_forced(i)) again.push_back(i);  // a region without faces
      continue;
    }
    if (taken[s.polygon[s.seeds[i]]]) again.push_back(i);
    else taken[s.polygon[s.seeds[i]]] = 1;
  }
  // Rare (a polygon shared by two regions, two forced seeds in one polygon,
  // an empty region): the region's best face in a free polygon, else the
  // free face of least error density anywhere, so every proxy floods some.
  std::sort(again.begin(), again.end());
  for (int i : again) {
    s.seeds[i] = -1;
    best[i] = std::numeric_limits<double>::infinity();
    best_has_area[i] = 0;
    for (int f = 0; f < nf; ++f)
      if (s.label[f] == i && !taken[s.polygon[f]]) consider(f, i);
    if (s.seeds[i] < 0)
      for (int f = 0; f < nf; ++f)
        if (!taken[s.polygon[f]] && on(s.label[f])) consider(f, i);
    if (s.seeds[i] >= 0) taken[s.polygon[s.seeds[i]]] = 1;
  }
}

namespace {

// The flooding proper, over an error function err(face, proxy), of the
// faces labelled -1 (all of them, or one region's for flood_within: the
// other labels are walls). Polygons: whether input polygons were cut into
// several triangles (otherwise a face is its own polygon, and the sibling
// lists are skipped).
template <bool Polygons, class Error>
void flood_with(VsaState& s, Error&& err) {
  const int nf = s.num_faces(), k = s.num_proxies();
  s.face_error_valid = false;
  auto& heap = s.heap;
  heap.clear();
  // Lowest error a face has been queued with: a queued entry of higher error
  // can never be the one that labels the face, so it is not queued at all.
  auto& queued = s.queued_error;
  queued.assign(nf, std::numeric_limits<double>::infinity());
  auto push_neighbours = [&](int f, int i) {
    for (int g : s.adjacency.of(f))
      if (s.label[g] < 0) {
        const double e = err(g, i);
        if (!(e < queued[g])) continue;
        queued[g] = e;
        heap.push({e, (std::uint64_t(std::uint32_t(g)) << 32) | std::uint32_t(i)});
      }
  };
  // A face is taken with all triangles of its input polygon.
  auto take = [&](int face, int proxy) {
    if constexpr (!Polygons) {
      s.label[face] = proxy;
      push_neighbours(face, proxy);
      return;
    }
    for (int u : s.siblings(face))
      if (s.label[u] < 0) s.label[u] = proxy;
    for (int u : s.siblings(face)) push_neighbours(u, proxy);
  };
  for (int i = 0; i < k; ++i)
    if (s.seeds[i] >= 0 && s.label[s.seeds[i]] < 0)
      for (int u : s.siblings(s.seeds[i])) s.label[u] = i;
  for (int i = 0; i < k; ++i)
    if (s.seeds[i] >= 0 && s.label[s.seeds[i]] == i)
      for (int u : s.siblings(s.seeds[i])) push_neighbours(u, i);
  while (!heap.empty()) {
    const FloodEntry e = heap.pop();
    const int face = int(e.key >> 32), proxy = int(e.key & 0xffffffffu);
    if (s.label[face] >= 0) continue;
    take(face, proxy);
  }
  // Faces no seed reached: only components of zero area are never seeded.
  // They take the proxy of least error; having no area they weigh nothing.
  for (int f = 0; f < nf; ++f) {
    if (s.label[f] >= 0) continue;
    int best = 0;
    double best_error = std::numeric_limits<double>::infinity();
    for (int i = 0; i < k; ++i) {
      const double e = err(f, i);
      if (e < best_error) best_error = e, best = i;
    }
    for (int u : s.siblings(f))
      if (s.label[u] < 0) s.label[u] = best;
  }
}

template <class Error>
void flood_with_any(VsaState& s, Error&& err) {
  s.label.assign(s.num_faces(), -1);
  if (s.num_polygons == s.num_faces()) flood_with<false>(s, err);
  else flood_with<true>(s, err);
}

}  // namespace

void flood_within(VsaState& s, std::span<const int> faces) {
  for (int f : faces) s.label[f] = -1;
  auto err = [&](int f, int i) { return s.cached_error(f, i); };
  if (s.num_polygons == s.num_faces()) flood_with<false>(s, err);
  else flood_with<true>(s, err);
}

void flood(VsaState& s) {
  // All planes (the planar engine, and the first phase of the hybrid one):
  // the same errors as VsaState::error from flat per-proxy normals, without
  // the variant dispatch in the innermost loop.
  auto& normal = s.plane_normal;
  auto& offset = s.plane_offset;
  if (!flat_planes(s.num_proxies(), [&](int i) -> const Proxy& { return s.proxies[i].shape; }, normal, offset)) {
    flood_with_any(s, [&](int f, int i) { return s.cached_error(f, i); });
    return;
  }
  const auto& F = s.faces;
  if (s.options.metric == Metric::L21) {
    flood_with_any(s, [&](int f, int i) { return (F.normal[f] - normal[i]).squaredNorm() * F.area[f]; });
  } else {
    flood_with_any(s, [&](int f, int i) {
      const auto& t = F.triangles[f];
      const Eigen::Vector3d& n = normal[i];
      return l2_error_from_distances(n.dot(F.positions[t[0]]) - offset[i],
                                     n.dot(F.positions[t[1]]) - offset[i],
                                     n.dot(F.positions[t[2]]) - offset[i], F.area[f]);
    });
  }
}

}  // namespace hvsa::detail
