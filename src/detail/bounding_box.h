// The axis-aligned bounding box of a point set.
#pragma once
#include <Eigen/Core>
#include <array>
#include <span>

namespace hvsa::detail {

struct BoundingBox {
  Eigen::Vector3d lo = Eigen::Vector3d::Zero(), hi = Eigen::Vector3d::Zero();
  Eigen::Vector3d centre() const { return 0.5 * (lo + hi); }
  double diagonal() const { return (hi - lo).norm(); }
};

/// Both corners at the origin for no points.
inline BoundingBox bounding_box(std::span<const Eigen::Vector3d> points) {
  BoundingBox box;
  if (points.empty()) return box;
  box.lo = box.hi = points[0];
  for (const auto& p : points) {
    box.lo = box.lo.cwiseMin(p);
    box.hi = box.hi.cwiseMax(p);
  }
  return box;
}

/// The box of the points the triangles use: a point no triangle uses (an
/// isolated vertex of the file, far away) does not size the surface. All
/// the points when there is no triangle.
inline BoundingBox bounding_box(std::span<const Eigen::Vector3d> points,
                                std::span<const std::array<int, 3>> triangles) {
  if (triangles.empty()) return bounding_box(points);
  BoundingBox box;
  bool first = true;
  for (const auto& t : triangles)
    for (int v : t) {
      if (v < 0 || static_cast<std::size_t>(v) >= points.size()) continue;
      const Eigen::Vector3d& p = points[v];
      if (first) box.lo = box.hi = p, first = false;
      box.lo = box.lo.cwiseMin(p);
      box.hi = box.hi.cwiseMax(p);
    }
  return first ? bounding_box(points) : box;
}

}  // namespace hvsa::detail
