// The OpenCASCADE surface of a proxy, framed around the region it carries
// (seams and poles put away from it), with the parameters of a point.
#pragma once
#include <Geom_Surface.hxx>
#include <gp_Pnt2d.hxx>
#include <functional>
#include <limits>
#include <string>
#include <vector>

#include "hvsa/proxy.h"

namespace hvsa::step_export {

struct FramedSurface {
  Handle(Geom_Surface) surface;
  /// Parameters (u, v) of the point of the surface nearest p, not unwrapped.
  std::function<gp_Pnt2d(const Eigen::Vector3d& p)> parameters;
  double u_period = 0, v_period = 0;  ///< 0: not periodic in that parameter
  /// Parameters a face may use (a sphere's poles, a cone's apex).
  double v_min = -std::numeric_limits<double>::infinity();
  double v_max = std::numeric_limits<double>::infinity();
  double u_min = -std::numeric_limits<double>::infinity();
  double u_max = std::numeric_limits<double>::infinity();
  bool exact = true;  ///< false: an approximation (a blend's pipe)
  /// The surface is bounded all round (a sphere, a ring torus): a region
  /// without a boundary is all of it.
  bool closed = false;
  double approximation_error = 0;
};

/// The surface of `proxy` for a region whose boundary and vertices are
/// `points` (seams are put on the far side of them). `tolerance` bounds a
/// blend pipe's approximation. `variant` 1 turns a sphere's poles by 90°
/// about the region's centre direction, 2 puts a pole at the region's
/// centre (further tries when a pole falls in the region). Throws std::runtime_error when OpenCASCADE cannot make it.
FramedSurface framed_surface(const Proxy& proxy, const std::vector<Eigen::Vector3d>& points,
                             double tolerance, int variant = 0);

}  // namespace hvsa::step_export
