#include "seam_path.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <functional>
#include <limits>
#include <queue>
#include <utility>

#include "mesh/face_adjacency.h"
#include "uv_loops.h"

namespace hvsa::step_export {

std::vector<int> inner_path(const Mesh& mesh, std::span<const int> triangles, int a, int b,
                            const std::vector<char>& avoid) {
  // The region's vertices, numbered locally, and its edges between usable ones.
  std::vector<int> ids;
  for (int t : triangles)
    for (int v : mesh.triangles[t]) ids.push_back(v);
  std::sort(ids.begin(), ids.end());
  ids.erase(std::unique(ids.begin(), ids.end()), ids.end());
  auto local = [&](int v) { return static_cast<int>(std::lower_bound(ids.begin(), ids.end(), v) - ids.begin()); };
  auto usable = [&](int v) { return v == a || v == b || !avoid[v]; };
  if (!std::binary_search(ids.begin(), ids.end(), a) || !std::binary_search(ids.begin(), ids.end(), b)) return {};
  std::vector<std::vector<int>> next(ids.size());
  for (int t : triangles)
    for (int j = 0; j < 3; ++j) {
      const int u = mesh.triangles[t][j], w = mesh.triangles[t][(j + 1) % 3];
      if (!usable(u) || !usable(w)) continue;
      next[local(u)].push_back(local(w));
      next[local(w)].push_back(local(u));
    }
  // Dijkstra from a.
  const int from = local(a), to = local(b);
  std::vector<double> dist(ids.size(), std::numeric_limits<double>::infinity());
  std::vector<int> back(ids.size(), -1);
  using Item = std::pair<double, int>;
  std::priority_queue<Item, std::vector<Item>, std::greater<Item>> queue;
  dist[from] = 0;
  queue.push({0.0, from});
  while (!queue.empty()) {
    const auto [d, i] = queue.top();
    queue.pop();
    if (d > dist[i]) continue;
    if (i == to) break;
    for (int j : next[i]) {
      const double e = d + (mesh.positions[ids[j]] - mesh.positions[ids[i]]).norm();
      if (e < dist[j]) dist[j] = e, back[j] = i, queue.push({e, j});
    }
  }
  if (back[to] < 0) return {};
  std::vector<int> path;
  for (int i = to; i >= 0; i = back[i]) path.push_back(ids[i]);
  std::reverse(path.begin(), path.end());
  return path;
}

std::vector<Eigen::Vector3d> through_triangles(const Mesh& mesh, std::span<const int> triangles, int a, int b) {
  std::vector<std::array<int, 3>> local;
  local.reserve(triangles.size());
  for (int t : triangles) local.push_back(mesh.triangles[t]);
  const detail::FaceAdjacency adjacency = detail::build_face_adjacency(local);
  const std::size_t n = triangles.size();
  auto centroid = [&](int i) {
    const auto& t = mesh.triangles[triangles[i]];
    return Eigen::Vector3d((mesh.positions[t[0]] + mesh.positions[t[1]] + mesh.positions[t[2]]) / 3.0);
  };
  auto has = [&](int i, int v) {
    const auto& t = mesh.triangles[triangles[i]];
    return t[0] == v || t[1] == v || t[2] == v;
  };
  // Dijkstra over the triangles from those around a to one around b.
  std::vector<double> dist(n, std::numeric_limits<double>::infinity());
  std::vector<int> back(n, -1);
  using Item = std::pair<double, int>;
  std::priority_queue<Item, std::vector<Item>, std::greater<Item>> queue;
  for (std::size_t i = 0; i < n; ++i)
    if (has(static_cast<int>(i), a)) {
      dist[i] = (centroid(static_cast<int>(i)) - mesh.positions[a]).norm();
      queue.push({dist[i], static_cast<int>(i)});
    }
  int end = -1;
  while (!queue.empty()) {
    const auto [d, i] = queue.top();
    queue.pop();
    if (d > dist[i]) continue;
    if (has(i, b)) {
      end = i;
      break;
    }
    for (int j : adjacency.of(i)) {
      const double e = d + (centroid(j) - centroid(i)).norm();
      if (e < dist[j]) dist[j] = e, back[j] = i, queue.push({e, j});
    }
  }
  if (end < 0) return {};
  std::vector<Eigen::Vector3d> points = {mesh.positions[b]};
  for (int i = end; i >= 0; i = back[i]) {
    points.push_back(centroid(i));
    if (back[i] >= 0) {  // the midpoint of the edge the two triangles share
      Eigen::Vector3d sum = Eigen::Vector3d::Zero();
      for (int v : local[i])
        if (has(back[i], v)) sum += mesh.positions[v];
      points.push_back(0.5 * sum);
    }
  }
  points.push_back(mesh.positions[a]);
  std::reverse(points.begin(), points.end());
  return points;
}

std::vector<gp_Pnt2d> inner_seam(const Mesh& mesh, const FramedSurface& surface, const RegionBoundary& boundary,
                                 std::span<const int> triangles, int ia, int ib, gp_Pnt2d from, gp_Pnt2d to) {
  std::vector<char> avoid(mesh.num_vertices(), 0);
  for (const Loop& l : boundary.loops)
    for (const Chain& c : l.chains)
      for (int v : c.vertices) avoid[v] = 1;
  std::vector<Eigen::Vector3d> inner;
  for (int v : inner_path(mesh, triangles, ia, ib, avoid)) inner.push_back(mesh.positions[v]);
  // No inner vertices between the loops (a strip one triangle high): through
  // the triangles instead.
  if (inner.size() < 2) inner = through_triangles(mesh, triangles, ia, ib);
  std::vector<gp_Pnt2d> uv = {from};
  for (std::size_t i = 1; i < inner.size(); ++i) {
    const gp_Pnt2d raw = surface.parameters(inner[i]);
    uv.emplace_back(unwrap(raw.X(), uv.back().X(), surface.u_period), unwrap(raw.Y(), uv.back().Y(), surface.v_period));
  }
  if (inner.size() < 2 || uv.back().Distance(to) > 1e-9 * (1 + std::abs(to.X()) + std::abs(to.Y()))) return {from, to};
  uv.back() = to;
  return uv;
}

}  // namespace hvsa::step_export
