#include "seam_path.h"

#include <algorithm>
#include <functional>
#include <limits>
#include <queue>
#include <utility>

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

}  // namespace hvsa::step_export
