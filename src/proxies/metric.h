// Error metrics of a face against a proxy (paper eq. 1 and 2).
#pragma once
#include <Eigen/Core>

#include <span>

#include "hvsa/proxy.h"
#include "mesh/face_data.h"

namespace hvsa {

/// Eq. (1): (d1²+d2²+d3²+d1d2+d1d3+d2d3)|T|/6 with *signed* distances d_i of
/// the corners. For a plane this is the exact integral of d² over the
/// triangle, also when the triangle straddles the plane.
double l2_error(const Proxy& proxy, const Eigen::Vector3d& a, const Eigen::Vector3d& b,
                const Eigen::Vector3d& c, double area);

/// Same, from the corners' signed distances.
inline double l2_error_from_distances(double d1, double d2, double d3, double area) {
  return (d1 * d1 + d2 * d2 + d3 * d3 + d1 * d2 + d1 * d3 + d2 * d3) * area / 6.0;
}

/// Eq. (2): ||n_T - N||² |T| with N the proxy normal at the barycentre, flipped
/// when `flip` (the region's majority of faces disagrees with N).
double l21_error(const Proxy& proxy, const Eigen::Vector3d& face_normal,
                 const Eigen::Vector3d& barycenter, double area, bool flip = false);

/// L2 energy Σ eq.(1) of the faces against a proxy.
double l2_energy(const FaceData& faces, std::span<const int> face_ids, const Proxy& proxy);

}  // namespace hvsa
