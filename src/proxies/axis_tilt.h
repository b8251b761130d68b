// The two parameters by which the refinements of cylinders and cones tilt an
// axis: a(x0, x1) = b / |b|, b = a0 + x0 u + x1 v, with u, v ⟂ a0 fixed at
// the start, so the axis keeps unit length and the parameters are free.
// Then ∂a/∂x0 = (I − aaᵀ) u / |b| and ∂a/∂x1 = (I − aaᵀ) v / |b|. Also the
// coordinates of a point about such an axis, which both distances use.
#pragma once
#include <Eigen/Geometry>

namespace hvsa::detail {

struct AxisTilt {
  Eigen::Vector3d a0, u, v;
  explicit AxisTilt(const Eigen::Vector3d& axis) : a0(axis), u(axis.unitOrthogonal()), v(axis.cross(u)) {}
  /// The unit axis of the tilt (x0, x1), and |b| for the derivatives.
  Eigen::Vector3d axis(double x0, double x1, double& length) const {
    const Eigen::Vector3d b = a0 + x0 * u + x1 * v;
    length = b.norm();
    return b / length;
  }
  /// The same as the proxy's axis (unchanged when b vanishes).
  Eigen::Vector3d axis(double x0, double x1) const { return (a0 + x0 * u + x1 * v).normalized(); }
};

/// A point p in the frame of the axis (unit a) through o: its offset p − o,
/// height h = a·(p − o), radial part w = (p − o) − h a and radius ρ = |w|.
struct AxialPoint {
  Eigen::Vector3d offset;
  double h;
  Eigen::Vector3d w;
  double rho;
  AxialPoint(const Eigen::Vector3d& a, const Eigen::Vector3d& o, const Eigen::Vector3d& p)
      : offset(p - o), h(a.dot(offset)), w(offset - a * h), rho(w.norm()) {}
};

}  // namespace hvsa::detail
