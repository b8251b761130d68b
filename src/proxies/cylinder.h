// Cylinder proxies (paper §3.2): the fit, and its refinement (callable on a
// fit made without it: see ProxyTypeTraits::refine in proxies/proxy_types.h).
#pragma once
#include <Eigen/Core>
#include <optional>
#include <span>

#include "hvsa/approximate.h"
#include "hvsa/proxy.h"
#include "mesh/face_data.h"

namespace hvsa {

/// Cylinder (paper §3.2 and beyond): axis candidates from the robust mean of
/// the least-curvature directions of the region's vertices (`least_curvature`,
/// per vertex of faces.positions; rejected when their spread exceeds
/// options.max_axis_spread) and from the least eigenvector of the normal
/// covariance Σ|T| n nᵀ; for each, a Pratt circle of the barycentres projected
/// on the plane ⟂ axis, then (options.refine) Levenberg–Marquardt on the
/// geometric distance with the radius kept positive (r = r0·e^ρ). The
/// candidate of least L2 energy is returned; empty when no candidate is
/// admissible (isotropic normals, radius beyond the bound, too few faces).
std::optional<Cylinder> fit_cylinder(const FaceData& faces, std::span<const int> face_ids,
                                     std::span<const Eigen::Vector3d> least_curvature,
                                     const FitOptions& options = {});

namespace detail {

/// Levenberg–Marquardt on eq. (1) from `start`; `start` is kept when the
/// refined radius exceeds options.max_radius_ratio × the region's RMS size.
Cylinder refine_cylinder(const FaceData& d, std::span<const int> face_ids, const Cylinder& start,
                         const FitOptions& options);

}  // namespace detail

}  // namespace hvsa
