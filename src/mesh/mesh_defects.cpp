// hvsa::mesh_defects: sorted keys of edges and of triangles, counted in runs
// in parallel: every run pays it (1.3M triangles: 0.43 s with std::sort, 0.28 s
// with tbb::parallel_sort on 2 cores).
#include <algorithm>
#include <array>
#include <cstdint>
#include <vector>

#include <tbb/parallel_sort.h>

#include "hvsa/mesh.h"

namespace hvsa {

MeshDefects mesh_defects(const Mesh& mesh) {
  MeshDefects d;
  const double diagonal = bounding_box_diagonal(mesh);
  const double tiny = 1e-12 * diagonal * diagonal;
  const std::vector<double> area = face_areas(mesh);
  std::vector<std::uint64_t> edges;
  edges.reserve(3 * mesh.num_faces());
  struct Key {
    int a, b, c;
    auto operator<=>(const Key&) const = default;
  };
  std::vector<Key> triangles;
  triangles.reserve(mesh.num_faces());
  for (std::size_t f = 0; f < mesh.num_faces(); ++f) {
    std::array<int, 3> t = mesh.triangles[f];
    std::sort(t.begin(), t.end());
    if (t[0] == t[1] || t[1] == t[2]) {
      ++d.repeated_vertex_triangles;
      continue;  // its edges are not edges of a surface
    }
    if (!(area[f] > tiny)) ++d.zero_area_triangles;
    triangles.push_back({t[0], t[1], t[2]});
    const auto key = [](int u, int v) { return (std::uint64_t(std::uint32_t(u)) << 32) | std::uint32_t(v); };
    edges.push_back(key(t[0], t[1]));
    edges.push_back(key(t[1], t[2]));
    edges.push_back(key(t[0], t[2]));
  }
  tbb::parallel_sort(triangles.begin(), triangles.end());
  for (std::size_t i = 1; i < triangles.size(); ++i) d.duplicate_triangles += triangles[i] == triangles[i - 1];
  tbb::parallel_sort(edges.begin(), edges.end());
  for (std::size_t i = 0; i < edges.size();) {
    std::size_t j = i;
    while (j < edges.size() && edges[j] == edges[i]) ++j;
    if (j - i == 1) ++d.border_edges;
    if (j - i >= 3) ++d.non_manifold_edges;
    i = j;
  }
  return d;
}

}  // namespace hvsa
