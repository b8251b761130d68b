// The axis-aligned bounding box of a point set.
#pragma once
#include <Eigen/Core>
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

}  // namespace hvsa::detail
