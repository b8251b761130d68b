// Per-face quantities in flat arrays: what the hot loops (flooding, error
// evaluation, fitting) read, computed once per mesh.
#pragma once
#include <Eigen/Core>
#include <array>
#include <vector>

#include "hvsa/mesh.h"

namespace hvsa {

/// Face data of a mesh, expressed in a frame centred on the bounding-box
/// centre (`origin`) so that moments keep their precision for meshes far from
/// the coordinate origin.
struct FaceData {
  Eigen::Vector3d origin = Eigen::Vector3d::Zero();  ///< world position of the local origin
  std::vector<Eigen::Vector3d> positions;            ///< #V local vertex positions
  std::vector<std::array<int, 3>> triangles;         ///< #F vertex indices
  std::vector<double> area;                          ///< #F areas
  std::vector<Eigen::Vector3d> normal;     ///< #F unit normals (zero for a zero-area face)
  std::vector<Eigen::Vector3d> barycenter;  ///< #F barycentres (local frame)
  /// #F second moments ∫_T x xᵀ dA about the local origin, upper triangle
  /// (xx, xy, xz, yy, yz, zz): the exact covariance of the triangle, not of its barycentre.
  std::vector<std::array<double, 6>> second_moment;

  std::size_t size() const { return area.size(); }
};

FaceData compute_face_data(const Mesh& mesh);

/// What FaceData holds of the mesh's geometry alone: the frame's origin, the
/// positions in it and the face areas, computed as compute_face_data does
/// (the same areas bit for bit), without the per-face normals, barycentres
/// and moments (100 bytes a face more).
struct CentredGeometry {
  Eigen::Vector3d origin = Eigen::Vector3d::Zero();
  std::vector<Eigen::Vector3d> positions;  ///< #V local vertex positions
  std::vector<double> area;                ///< #F areas
};

CentredGeometry centred_geometry(const Mesh& mesh);

/// Exact second moment ∫_T x xᵀ dA of the triangle (a, b, c) about the origin,
/// upper triangle (xx, xy, xz, yy, yz, zz).
std::array<double, 6> triangle_second_moment(const Eigen::Vector3d& a, const Eigen::Vector3d& b,
                                             const Eigen::Vector3d& c);

}  // namespace hvsa
