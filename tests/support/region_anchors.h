// Positions of the vertices where three or more regions meet (the anchors of
// a segmentation), shared by the remeshing tests.
#pragma once
#include <set>
#include <vector>

#include "hvsa/mesh.h"

namespace hvsa::test {

inline std::vector<Eigen::Vector3d> anchors_of(const Mesh& m, const std::vector<int>& labels) {
  std::vector<std::set<int>> around(m.num_vertices());
  for (std::size_t f = 0; f < m.num_faces(); ++f)
    for (int v : m.triangles[f]) around[v].insert(labels[f]);
  std::vector<Eigen::Vector3d> out;
  for (std::size_t v = 0; v < m.num_vertices(); ++v)
    if (around[v].size() >= 3) out.push_back(m.positions[v]);
  return out;
}

}  // namespace hvsa::test
