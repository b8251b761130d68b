// Fitting a proxy to a set of faces.
#pragma once
#include <Eigen/Core>
#include <optional>
#include <span>

#include "hvsa/face_data.h"
#include "hvsa/proxy.h"

namespace hvsa {

/// Area-weighted sums over a set of faces, enough to fit a plane under either
/// metric and to know its energy in closed form; adding two of them gives the
/// moments of the union (used for merge costs).
struct PlaneMoments {
  double area = 0.0;
  Eigen::Vector3d normal_sum = Eigen::Vector3d::Zero();  ///< Σ |T| n_T
  Eigen::Vector3d first = Eigen::Vector3d::Zero();       ///< Σ |T| g_T = ∫ x dA
  Eigen::Matrix3d second = Eigen::Matrix3d::Zero();      ///< Σ ∫_T x xᵀ dA

  void add_face(const FaceData& faces, int f);
  PlaneMoments& operator+=(const PlaneMoments& other);
};

PlaneMoments plane_moments(const FaceData& faces, std::span<const int> face_ids);

/// L2 plane: through the area centroid, normal = eigenvector of the smallest
/// eigenvalue of the exact covariance ∫ (x-c)(x-c)ᵀ dA, oriented like Σ|T|n_T.
/// Degenerate data: zero total area gives the plane through the mean
/// barycentre with the mean normal (or +z); collinear data gives the plane that
/// contains the line and is closest to the mean normal. Never NaN.
Plane fit_plane_l2(const PlaneMoments& m);

/// L2,1 plane: normal = normalised Σ|T|n_T, through the area centroid. When the
/// normals cancel (|Σ|T|n_T| ≈ 0, e.g. a closed surface) the L2 normal is used.
Plane fit_plane_l21(const PlaneMoments& m);

/// Energy of the faces summed in `m` against their best plane, in closed form:
/// L2,1: 2A - 2|Σ|T|n_T|;  L2: smallest eigenvalue of the covariance.
double plane_fit_energy_l21(const PlaneMoments& m);
double plane_fit_energy_l2(const PlaneMoments& m);

/// Parameters of the sphere, cylinder and blend fits.
struct FitOptions {
  /// A sphere, cylinder or blend whose radius exceeds this many times the RMS
  /// distance of the region's barycentres to their centroid is rejected: the
  /// region is (nearly) flat and a plane serves it (paper §3.1: A → 0).
  double max_radius_ratio = 50.0;
  /// Cylinder axis from curvature: rejected as isotropic when the spread of the
  /// least-curvature directions, 1 − λ_max/trace of Σ w γγᵀ, exceeds this.
  double max_axis_spread = 0.25;
  /// Refine spheres and cylinders by Levenberg–Marquardt on the geometric distance.
  bool refine = true;
  /// Blends (paper §3.3): at most this many control points of h(t) and c(t)...
  int blend_max_control_points = 15;
  /// ... circles fitted to windows of this many barycentres ...
  int blend_window = 30;
  /// ... and rejected when std(radius)/mean(radius) exceeds this.
  double blend_max_radius_deviation = 0.1;
  /// Weight ω of the end linearity constraints, relative to the data weights.
  double blend_end_weight = 100.0;
  /// At most this many accepted Levenberg–Marquardt steps (and twice as many
  /// trials) on the corners' geometric distance after the paper's three steps
  /// (beyond the paper; 0 = none); it usually stops earlier, on a relative
  /// gain below 1e-6 (inexact data) or a vanishing residual (an exact blend,
  /// reached in about 20 steps). Each trial costs a closest-point query per
  /// corner.
  int blend_refine_iterations = 20;
};

/// L2 energy Σ eq.(1) of the faces against a proxy.
double l2_energy(const FaceData& faces, std::span<const int> face_ids, const Proxy& proxy);

/// Pratt's sphere through the area-weighted barycentres (paper §3.1), then
/// (options.refine) Levenberg–Marquardt on Σ|T| (|g − c| − r)². Empty when
/// fewer than 4 faces have area, the barycentres coincide, or the radius
/// exceeds options.max_radius_ratio × the region's RMS size (a flat region).
std::optional<Sphere> fit_sphere(const FaceData& faces, std::span<const int> face_ids,
                                 const FitOptions& options = {});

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

}  // namespace hvsa
