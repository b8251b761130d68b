#include <algorithm>
#include <cstdint>

#include "detail/group_by_key.h"
#include "mesh/face_adjacency.h"

namespace hvsa::detail {

FaceAdjacency build_face_adjacency(const std::vector<std::array<int, 3>>& triangles) {
  const int nf = static_cast<int>(triangles.size());
  struct EdgeFace {
    std::uint64_t key;
    int face;
  };
  std::vector<EdgeFace> edges;
  edges.reserve(3 * triangles.size());
  for (int f = 0; f < nf; ++f) {
    const auto& t = triangles[f];
    for (int k = 0; k < 3; ++k) {
      int u = t[k], v = t[(k + 1) % 3];
      if (u == v) continue;  // collapsed edge of a degenerate face
      if (u > v) std::swap(u, v);
      edges.push_back({(static_cast<std::uint64_t>(u) << 32) | static_cast<std::uint32_t>(v), f});
    }
  }
  std::sort(edges.begin(), edges.end(), [](const EdgeFace& a, const EdgeFace& b) {
    return a.key != b.key ? a.key < b.key : a.face < b.face;
  });

  std::vector<std::pair<int, int>> pairs;
  pairs.reserve(edges.size() * 2);
  for (std::size_t i = 0; i < edges.size();) {
    std::size_t j = i;
    while (j < edges.size() && edges[j].key == edges[i].key) ++j;
    for (std::size_t a = i; a < j; ++a)
      for (std::size_t b = a + 1; b < j; ++b) {
        if (edges[a].face == edges[b].face) continue;
        pairs.emplace_back(edges[a].face, edges[b].face);
        pairs.emplace_back(edges[b].face, edges[a].face);
      }
    i = j;
  }
  std::sort(pairs.begin(), pairs.end());
  pairs.erase(std::unique(pairs.begin(), pairs.end()), pairs.end());

  FaceAdjacency adj;
  group_by_key(nf, [&](auto&& emit) {
    for (const auto& p : pairs) emit(p.first, p.second);
  }, adj.offsets, adj.neighbours);
  return adj;
}

int label_components(const FaceAdjacency& adjacency, std::vector<int>& component) {
  const int nf = static_cast<int>(adjacency.offsets.size()) - 1;
  component.assign(nf, -1);
  std::vector<int> stack;
  int count = 0;
  for (int start = 0; start < nf; ++start) {
    if (component[start] >= 0) continue;
    component[start] = count;
    stack.push_back(start);
    while (!stack.empty()) {
      const int f = stack.back();
      stack.pop_back();
      for (int g : adjacency.of(f))
        if (component[g] < 0) {
          component[g] = count;
          stack.push_back(g);
        }
    }
    ++count;
  }
  return count;
}

}  // namespace hvsa::detail
