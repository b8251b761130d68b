// Torus proxies (beyond the paper: the fillets and rounds of CAD parts);
// the refinement is callable on a fit made without it (ProxyTypeTraits::refine).
#pragma once
#include <optional>
#include <span>

#include "hvsa/approximate.h"
#include "hvsa/proxy.h"
#include "mesh/face_data.h"

namespace hvsa {

/// Torus, in the frame of `faces` (like the other fits):
/// 1. Axis: a torus's normal lines all meet its axis, so the axis is the line
///    (direction a, |a| = 1, moment b) minimising Σ|T| (a·(g × n) + n·b)² over
///    the faces' barycentres g and unit normals n (centred and scaled); b is
///    eliminated and each eigenvector of the 3×3 Schur complement is an axis
///    candidate (the least one is the axis; the others are kept in case noise
///    or a narrow band blurs the order, and lose on energy otherwise).
/// 2. Meridian: per candidate, Pratt's circle of the barycentres in the
///    half-plane (ρ, h) about the axis gives R (= ρ₀), r, and the centre moved
///    along the axis by h₀. Works on narrow bands (fillets: a quarter of the
///    tube, any part of the turn) since the circle needs only an arc.
/// 3. The candidate of least L2 energy; then (options.refine)
///    detail::refine_torus.
/// Empty when fewer than 21 faces have area (three per parameter); when the normals are (nearly)
/// parallel (a plane: second eigenvalue of Σ|T| nnᵀ ≤ 1e-8 × its trace);
/// when the line fit is degenerate (non-finite); or when no candidate's
/// meridian circle is admissible: unbounded (a cylinder: its (ρ, h) are on a
/// line), centred on or across the axis (ρ₀ ≤ 0, not a torus of this
/// model), or R or r beyond options.max_radius_ratio × the RMS distance of
/// the barycentres to their centroid. A sphere patch (all normal lines
/// through one point: any line through it is an axis) gives a torus with
/// R ≈ 0, i.e. nearly the sphere, or nothing. Never a non-finite torus: a
/// returned torus satisfies is_valid.
std::optional<Torus> fit_torus(const FaceData& faces, std::span<const int> face_ids,
                               const FitOptions& options = {});

namespace detail {

/// Levenberg–Marquardt on eq. (1) (detail::L2Residuals) from `start` over 7
/// parameters: axis tilt (2), centre shift (3), log R, log r (so both stay
/// positive; a start with R = 0 keeps R = 0). Never worse than `start` in L2
/// energy. Empty only when `start` is not a valid torus or no face has area;
/// `start` is returned unchanged when the refined torus is not finite or its
/// R or r exceeds options.max_radius_ratio × the region's RMS size.
std::optional<Torus> refine_torus(const FaceData& d, std::span<const int> face_ids, const Torus& start,
                                  const FitOptions& options);

/// Levenberg–Marquardt as refine_torus, from `start` seen as the torus of
/// curvature 0 (R = ∞) whose centre lies towards the faces: a cylinder that
/// is truly a narrow band of a big torus (fandisk's top face) bends into it,
/// which a fit from the normal lines, blurred on such a band, misses. Empty
/// when fewer than 21 faces have area, when no step is taken, or when the
/// refined torus has no finite R (κ = 0) or R or r beyond
/// options.max_radius_ratio × the region's RMS size (it is the cylinder).
std::optional<Torus> torus_from_cylinder(const FaceData& d, std::span<const int> face_ids, const Cylinder& start,
                                         const FitOptions& options);

}  // namespace detail

}  // namespace hvsa
