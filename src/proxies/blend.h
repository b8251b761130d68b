// Rolling-ball blend proxies (paper §3.3): the fit, and its refinement
// (callable on a fit made without it: see ProxyTypeTraits::refine).
#pragma once
#include <optional>
#include <span>

#include "hvsa/approximate.h"
#include "hvsa/proxy.h"
#include "mesh/face_data.h"

namespace hvsa {

/// Rolling-ball blend (paper §3.3): (1) a clamped uniform quadratic B-spline
/// h(t) with at most options.blend_max_control_points control points through
/// the barycentres, parameters from the projection on their least-squares line
/// (or, for ring-shaped regions, their angle around the centroid, whichever
/// fits better), with the end linearity constraints ω(p0 − 2p1 + p2) = 0 and
/// ω(pn−2 − 2pn−1 + pn) = 0; (2) parameters corrected so that g − h(t) ⟂ h′(t),
/// barycentres sorted by t and windows of options.blend_window of them
/// projected on the plane through h(t_mid) ⟂ h′(t_mid), a Pratt circle in each;
/// (3) rejected when std/mean of the radii exceeds
/// options.blend_max_radius_deviation, else the centre trajectory c(t) fitted
/// as another B-spline to the circle centres and r = their mean radius.
/// Empty when the region has fewer than two windows of faces or a step fails.
std::optional<Blend> fit_blend(const FaceData& faces, std::span<const int> face_ids,
                               const FitOptions& options = {});

namespace detail {

/// Levenberg–Marquardt on the corners (at most options.blend_refine_iterations
/// steps; exact blends are recovered to rounding);
/// `start` is kept when the refined path is not admissible; empty when the
/// refinement diverged.
std::optional<Blend> refine_blend(const FaceData& d, std::span<const int> face_ids, const Blend& start,
                                  const FitOptions& options);

/// A blend grown from a refined cylinder: the straight path of three control
/// points along its axis across the region, its radius, refined as
/// refine_blend. A cylinder bent about a distant axis (a torus, or a fillet
/// that follows a curved edge) is a blend whose path bends, and this start
/// gets there where fit_blend's windows do not: on a wide band the
/// barycentres' principal direction may run across the tube, and on one
/// bent into an arc they look like a ring. One quadratic segment suffices
/// for a start (on fandisk's bent bands 3 control points gave the torus's
/// energy, 4-7 up to twice it). Empty when the refinement diverged, the
/// region has fewer faces with area than two of fit_blend's windows, or the
/// cylinder is degenerate (a zero or non-finite axis, a radius not positive
/// or not finite).
std::optional<Blend> blend_from_cylinder(const FaceData& d, std::span<const int> face_ids, const Cylinder& start,
                                         const FitOptions& options);

}  // namespace detail

}  // namespace hvsa
