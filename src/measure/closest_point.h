// Closest-point queries on a surface (a CGAL AABB tree of its faces of
// positive area), in the surface's local frame.
#pragma once

#include <CGAL/AABB_traits.h>
#include <CGAL/AABB_tree.h>
#include <CGAL/AABB_triangle_primitive.h>
#include <CGAL/Simple_cartesian.h>

#include <cmath>
#include <vector>

#include "measure/surface_samples.h"

namespace hvsa::detail {

class ClosestPoint {
 public:
  explicit ClosestPoint(const Surface& s) {
    triangles_.reserve(s.faces.size());
    auto point = [](const Eigen::Vector3d& p) { return Kernel::Point_3(p.x(), p.y(), p.z()); };
    for (int f : s.faces)
      triangles_.emplace_back(point(s.corner(f, 0)), point(s.corner(f, 1)), point(s.corner(f, 2)));
    tree_.insert(triangles_.cbegin(), triangles_.cend());
    // Both built now: queries from several threads then only read the tree.
    tree_.build();
    tree_.accelerate_distance_queries();
  }
  /// Each query starts from the tree's own hint (its nearest reference
  /// point). The previous answer as hint was tried: 4x slower, as
  /// consecutive samples (vertex order, face order) are often far apart.
  double distance(const Eigen::Vector3d& p) const {
    return std::sqrt(tree_.squared_distance(Kernel::Point_3(p.x(), p.y(), p.z())));
  }

 private:
  using Kernel = CGAL::Simple_cartesian<double>;
  using Triangle = Kernel::Triangle_3;
  using Primitive = CGAL::AABB_triangle_primitive<Kernel, std::vector<Triangle>::const_iterator>;
  using Tree = CGAL::AABB_tree<CGAL::AABB_traits<Kernel, Primitive>>;

  std::vector<Triangle> triangles_;
  Tree tree_;
};

}  // namespace hvsa::detail
