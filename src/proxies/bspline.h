// Uniform quadratic B-spline curves, clamped at both ends (the end control
// points are interpolated and the end tangents point along the end legs of the
// control polygon), as piecewise quadratic Bézier segments, with the closest
// point of a point on the curve extended by rays along its end tangents.
#pragma once
#include <Eigen/Core>
#include <span>
#include <vector>

namespace hvsa::detail {

/// Basis N_{j,2}(t) of the clamped uniform quadratic B-spline with n+1
/// control points at t in [0,1]: writes the three non-zero values and returns
/// the index of the first; (n+1) >= 3.
int quadratic_basis(int num_control, double t, double out[3]);

/// Point and first derivative (d/dt) of the curve at t in [0,1].
Eigen::Vector3d curve_point(std::span<const Eigen::Vector3d> control, double t);
Eigen::Vector3d curve_derivative(std::span<const Eigen::Vector3d> control, double t);

struct ClosestOnCurve {
  Eigen::Vector3d point;  ///< closest point on curve or rays
  double t;               ///< curve parameter, < 0 or > 1 on the rays (arc length beyond the ends / |c'|)
  double distance;
};

/// Closest point to p on the curve extended at both ends by rays along the
/// end tangents. Each Bézier segment's distance derivative is a cubic in its
/// local parameter; its roots are bracketed between the cubic's critical
/// points and found by Newton steps safeguarded by bisection.
ClosestOnCurve closest_on_extended_curve(std::span<const Eigen::Vector3d> control,
                                         const Eigen::Vector3d& p);

/// The same search for many points on one curve: the Bézier segments, their
/// bounding balls and the end rays are computed once.
class ExtendedCurve {
 public:
  explicit ExtendedCurve(std::span<const Eigen::Vector3d> control);
  ExtendedCurve(const ExtendedCurve&) = delete;  // segments_ may point into local_
  ExtendedCurve& operator=(const ExtendedCurve&) = delete;
  ClosestOnCurve closest(const Eigen::Vector3d& p) const;

 private:
  struct Segment {
    Eigen::Vector3d b0, e1, e2;  ///< b(u) = b0 + 2u e1 + u² e2
    Eigen::Vector3d mid;         ///< centre of a ball holding the segment
    double reach;                ///< its radius
  };
  // Curves of up to kLocal segments (every fitted blend) keep them here, so
  // that a single query allocates nothing.
  static constexpr int kLocal = 16;
  Segment local_[kLocal];
  std::vector<Segment> more_;
  const Segment* segments_ = nullptr;
  int num_segments_ = 0;
  Eigen::Vector3d front_, back_, front_dir_, back_dir_;
};

}  // namespace hvsa::detail
