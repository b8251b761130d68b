// Cone proxies (beyond the paper: chamfers and countersinks are cones); the
// refinement is callable on a fit made without it (ProxyTypeTraits::refine).
#pragma once
#include <optional>
#include <span>

#include "hvsa/approximate.h"
#include "hvsa/proxy.h"
#include "mesh/face_data.h"

namespace hvsa {

/// Cone from the faces' normals and barycentres (area-weighted):
/// - axis: a cone's normals all make the same angle with its axis, so they
///   lie in a plane ⟂ axis; the axis is the least eigenvector of their
///   centred covariance;
/// - apex: every tangent plane passes through the apex, so it is the
///   least-squares point of the face planes;
/// - half-angle: the line through the origin of the (h, ρ) half-plane that
///   best fits the barycentres (principal direction), and the axis is
///   oriented into the nappe that holds them;
/// - then (options.refine) Levenberg–Marquardt on eq. (1), the exact
///   distance to the nappe (6 parameters: axis tilt, apex, angle).
/// Empty when fewer than 18 faces have area (three per parameter); when the normals are nearly
/// parallel (a plane) or nearly ⟂ one direction (mean (n·axis)² below half
/// of sin² kMinConeHalfAngle: a cylinder); when the half-angle falls outside
/// [kMinConeHalfAngle, kMaxConeHalfAngle]; when the apex is farther than
/// options.max_radius_ratio × the region's RMS size from its centroid; or
/// when a parameter is not finite.
std::optional<Cone> fit_cone(const FaceData& faces, std::span<const int> face_ids,
                             const FitOptions& options = {});

namespace detail {

/// Levenberg–Marquardt on eq. (1) from `start`; `start` when the refined cone
/// leaves the half-angle bounds or the apex bound, or is not finite. Never
/// worse than `start`.
Cone refine_cone(const FaceData& d, std::span<const int> face_ids, const Cone& start,
                 const FitOptions& options);

}  // namespace detail

}  // namespace hvsa
