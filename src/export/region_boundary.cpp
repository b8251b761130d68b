#include "region_boundary.h"

#include "detail/group_by_key.h"

#include <algorithm>
#include <cstdint>
#include <unordered_map>

namespace hvsa::step_export {
namespace {

std::uint64_t key(int a, int b) {
  return (static_cast<std::uint64_t>(static_cast<std::uint32_t>(a)) << 32) | static_cast<std::uint32_t>(b);
}

struct HalfEdge {
  int from, to, triangle;
};

}  // namespace

std::vector<RegionBoundary> region_boundaries(const Mesh& mesh, const std::vector<int>& labels, int k) {
  std::vector<RegionBoundary> out(k);
  // Directed edges grouped by their first vertex: (second vertex, triangle).
  std::vector<int> row;
  std::vector<std::pair<int, int>> directed;
  detail::group_by_key(
      mesh.num_vertices(),
      [&](auto emit) {
        for (std::size_t t = 0; t < mesh.num_faces(); ++t) {
          const auto& tri = mesh.triangles[t];
          for (int i = 0; i < 3; ++i) emit(tri[i], std::pair<int, int>(tri[(i + 1) % 3], static_cast<int>(t)));
        }
      },
      row, directed);
  // The triangle of directed edge a -> b; -1 when two triangles hold it
  // (non-manifold or inconsistently oriented there), -2 when none does (a
  // mesh border).
  auto find = [&](int a, int b) {
    int found = -2;
    for (int j = row[a]; j < row[a + 1]; ++j)
      if (directed[j].first == b) {
        if (found != -2) return -1;
        found = directed[j].second;
      }
    return found;
  };

  // Boundary half-edges of each region, and the degree of every vertex in the
  // boundary graph (an edge between two regions counted once).
  std::vector<std::vector<HalfEdge>> boundary(k);
  std::vector<int> degree(mesh.num_vertices(), 0);
  for (std::size_t t = 0; t < mesh.num_faces(); ++t) {
    const int r = labels[t];
    const auto& tri = mesh.triangles[t];
    if (tri[0] == tri[1] || tri[1] == tri[2] || tri[0] == tri[2]) {
      out[r].problem = "a triangle with a repeated vertex";
      continue;
    }
    for (int i = 0; i < 3; ++i) {
      const int a = tri[i], b = tri[(i + 1) % 3];
      const int here = find(a, b), across = find(b, a);
      if (here == -1 || across == -1) {
        out[r].problem = "non-manifold edge " + std::to_string(a) + "-" + std::to_string(b);
        continue;
      }
      const int other = across >= 0 ? labels[across] : -1;
      if (other == r) continue;
      boundary[r].push_back({a, b, static_cast<int>(t)});
      if (other < 0 || a < b) ++degree[a], ++degree[b];
    }
  }

  for (int r = 0; r < k; ++r) {
    if (!out[r].problem.empty()) continue;
    auto& edges = boundary[r];
    std::unordered_map<int, std::vector<int>> outgoing;  // vertex -> indices into edges
    std::unordered_map<std::uint64_t, int> edge_index;
    for (std::size_t e = 0; e < edges.size(); ++e) {
      outgoing[edges[e].from].push_back(static_cast<int>(e));
      edge_index[key(edges[e].from, edges[e].to)] = static_cast<int>(e);
    }
    // The boundary edge that leaves v after arriving by edge e: turning
    // around v through the region's triangles keeps the region on the left
    // at a vertex where it touches itself.
    auto next_edge = [&](int e) -> int {
      const int v = edges[e].to;
      const auto& list = outgoing[v];
      if (list.size() == 1) return list[0];
      int t = edges[e].triangle;
      for (std::size_t guard = 0; guard < 64; ++guard) {
        const auto& tri = mesh.triangles[t];
        int i = 0;
        while (tri[i] != v) ++i;
        const int w = tri[(i + 1) % 3];
        auto it = edge_index.find(key(v, w));
        if (it != edge_index.end()) return it->second;
        const int across = find(w, v);
        if (across < 0 || labels[across] != r) return -1;
        t = across;
      }
      return -1;
    };
    std::vector<char> used(edges.size(), 0);
    for (std::size_t start = 0; start < edges.size() && out[r].problem.empty(); ++start) {
      if (used[start]) continue;
      std::vector<int> loop;  // edge indices
      int e = static_cast<int>(start);
      while (e >= 0 && !used[e]) {
        used[e] = 1;
        loop.push_back(e);
        e = next_edge(e);
      }
      if (e != static_cast<int>(start)) {
        out[r].problem = "a boundary loop does not close at vertex " + std::to_string(edges[loop.back()].to);
        break;
      }
      if (loop.size() < 3) {
        out[r].problem = "a boundary loop of " + std::to_string(loop.size()) + " edges";
        break;
      }
      // Start at a corner, else at the smallest vertex, so that the region
      // across sees the same chains.
      std::size_t first = 0;
      bool has_corner = false;
      for (std::size_t i = 0; i < loop.size(); ++i)
        if (degree[edges[loop[i]].from] != 2) { first = i; has_corner = true; break; }
      if (!has_corner)
        for (std::size_t i = 1; i < loop.size(); ++i)
          if (edges[loop[i]].from < edges[loop[first]].from) first = i;
      std::rotate(loop.begin(), loop.begin() + static_cast<long>(first), loop.end());
      Loop result;
      Chain chain{{edges[loop[0]].from}};
      for (int index : loop) {
        const int to = edges[index].to;
        chain.vertices.push_back(to);
        if (degree[to] != 2) {
          result.chains.push_back(std::move(chain));
          chain = Chain{{to}};
        }
      }
      if (chain.vertices.size() > 1) result.chains.push_back(std::move(chain));
      out[r].loops.push_back(std::move(result));
    }
    if (out[r].problem.empty() && out[r].loops.empty()) {
      out[r].problem = "no boundary (a closed region)";
      out[r].closed = true;
    }
  }
  return out;
}

}  // namespace hvsa::step_export
