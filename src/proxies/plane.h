// Plane proxies (CSAD04, paper §2): the closed-form fits under L2 and L2,1
// from area-weighted moments, and their energies.
#pragma once
#include <Eigen/Core>
#include <span>
#include <variant>
#include <vector>

#include "hvsa/approximate.h"
#include "hvsa/proxy.h"
#include "mesh/face_data.h"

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

/// The plane of face f (through its barycentre; +z normal for a zero-area
/// face): where a new proxy starts.
Plane plane_through_face(const FaceData& faces, int f);

/// When proxy_of(i) is a plane for every i < k: their unit normals and
/// offsets n·p as flat arrays (the planar flooding's inner loop reads only
/// these), and true; false and the arrays untouched otherwise.
template <class ProxyOf>
bool flat_planes(int k, ProxyOf&& proxy_of, std::vector<Eigen::Vector3d>& normal,
                 std::vector<double>& offset) {
  for (int i = 0; i < k; ++i)
    if (!std::holds_alternative<Plane>(proxy_of(i))) return false;
  normal.resize(k);
  offset.resize(k);
  for (int i = 0; i < k; ++i) {
    const Plane& p = std::get<Plane>(proxy_of(i));
    normal[i] = p.normal;
    offset[i] = p.normal.dot(p.point);
  }
  return true;
}

/// The plane of least energy under `metric`.
Plane fit_plane(const PlaneMoments& m, Metric metric);

/// Energy of the faces summed in `m` against their best plane, in closed form:
/// L2,1: 2A - 2|Σ|T|n_T|;  L2: smallest eigenvalue of the covariance.
double plane_fit_energy_l21(const PlaneMoments& m);
double plane_fit_energy_l2(const PlaneMoments& m);

}  // namespace hvsa
