// Per-vertex curvature from the normal-cycle tensor of Cohen-Steiner & Morvan
// (SoCG 2003), averaged over a k-ring neighbourhood.
#pragma once
#include <Eigen/Core>
#include <vector>

#include "hvsa/mesh.h"

namespace hvsa {

struct VertexCurvature {
  double k_min = 0, k_max = 0;  ///< principal curvatures, k_min <= k_max (convex > 0 for outward normals)
  Eigen::Vector3d dir_min = Eigen::Vector3d::Zero();  ///< unit minimum-curvature direction (unoriented)
  Eigen::Vector3d dir_max = Eigen::Vector3d::Zero();  ///< unit maximum-curvature direction
  /// Direction of the principal curvature of least magnitude: the axis of a
  /// cylinder, convex or concave. (The paper's "minimum curvature direction".)
  Eigen::Vector3d dir_least = Eigen::Vector3d::Zero();
  Eigen::Vector3d normal = Eigen::Vector3d::Zero();   ///< area-weighted vertex normal
  bool valid = false;  ///< false for vertices with no manifold edge nearby (isolated, all-degenerate)
};

/// T(v) = 1/|B| Σ_e β(e) |e| ē ēᵀ over the edges of the faces of the `rings`-ring
/// B of v, β the signed dihedral angle. Careful: in this tensor each tangent
/// eigenvalue is the curvature along the *other* tangent eigenvector, so the
/// eigenvector of the largest |eigenvalue| is the direction of least curvature. Boundary and
/// non-manifold edges carry no dihedral angle and are skipped.
/// \pre rings >= 1
std::vector<VertexCurvature> curvature_tensor(const Mesh& mesh, int rings = 2);

}  // namespace hvsa
