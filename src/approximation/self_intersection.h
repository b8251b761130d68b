// Which triangles of a mesh cross another one (CGAL's box-intersection
// test): the global check that the local fold tests of decimation and
// fitting cannot make.
#pragma once
#include <Eigen/Core>
#include <array>
#include <vector>

namespace hvsa::detail {

/// Indices of the triangles that intersect another triangle other than
/// along a shared edge or vertex (CGAL also reports a degenerate triangle,
/// paired with itself), in increasing order. Triangles with a
/// repeated vertex are ignored.
std::vector<int> self_intersecting_triangles(const std::vector<Eigen::Vector3d>& positions,
                                             const std::vector<std::array<int, 3>>& triangles);

}  // namespace hvsa::detail
