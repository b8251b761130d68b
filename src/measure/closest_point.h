// Closest-point queries on a surface (a CGAL AABB tree of its faces of
// positive area), in the surface's local frame.
#pragma once

#include <CGAL/AABB_traits.h>
#include <CGAL/AABB_tree.h>
#include <CGAL/Simple_cartesian.h>

#include <cmath>
#include <vector>

#include "measure/surface_samples.h"

namespace hvsa::detail {

class ClosestPoint {
 public:
  explicit ClosestPoint(const Surface& s) {
    tree_.insert(s.faces.cbegin(), s.faces.cend(), &s);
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
  /// The same from a hint, which must be a point of one of the tree's faces:
  /// the search starts with its distance as the bound, so a hint near the
  /// answer prunes nearly the whole tree.
  double distance(const Eigen::Vector3d& p, const Eigen::Vector3d& hint) const {
    return std::sqrt(tree_.squared_distance(point(p), point(hint)));
  }

 private:
  using Kernel = CGAL::Simple_cartesian<double>;
  static Kernel::Point_3 point(const Eigen::Vector3d& p) { return Kernel::Point_3(p.x(), p.y(), p.z()); }

  // A face by its index; its triangle made from the surface's positions when
  // the tree asks (a stored copy of every triangle was 72 bytes a face).
  struct FacePrimitive {
    using Id = int;
    using Datum = Kernel::Triangle_3;
    using Point = Kernel::Point_3;
    using Shared_data = const Surface*;
    FacePrimitive() = default;
    FacePrimitive(std::vector<int>::const_iterator it, const Surface*) : face(*it) {}
    static Shared_data construct_shared_data(const Surface* s) { return s; }
    Id id() const { return face; }
    Datum datum(Shared_data s) const {
      return Datum(point(s->corner(face, 0)), point(s->corner(face, 1)), point(s->corner(face, 2)));
    }
    Point reference_point(Shared_data s) const { return point(s->corner(face, 0)); }
    int face = 0;
  };
  using Tree = CGAL::AABB_tree<CGAL::AABB_traits<Kernel, FacePrimitive>>;

  Tree tree_;
};

}  // namespace hvsa::detail
