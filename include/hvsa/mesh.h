// The triangle mesh every algorithm of hvsa works on.
#pragma once
#include <Eigen/Core>
#include <Eigen/Geometry>
#include <array>
#include <cstddef>
#include <string>
#include <vector>

namespace hvsa {

/// An indexed triangle mesh. Faces may be degenerate (zero area), touch at
/// non-manifold edges and form several connected components: every algorithm
/// accepts that.
struct Mesh {
  std::vector<Eigen::Vector3d> positions;    ///< #V vertex positions
  std::vector<std::array<int, 3>> triangles;  ///< #F triples of indices into positions
  /// Per triangle: the index of the input face (polygon) it was cut from, so
  /// that results can be reported in input face order. Empty means identity.
  std::vector<int> source_face;
  /// Number of faces in the input file (>= 1 per polygon); 0 means #F.
  std::size_t input_face_count = 0;

  std::size_t num_faces() const { return triangles.size(); }
  std::size_t num_vertices() const { return positions.size(); }
  std::size_t num_input_faces() const {
    return input_face_count ? input_face_count : triangles.size();
  }
};

/// Checks indices and coordinates (finite, bounding-box diagonal within
/// 1e-60 .. 1e60); throws InputError naming `what` otherwise.
void validate(const Mesh& mesh, const std::string& what = "mesh");

/// Area of each triangle (0 for a degenerate one), as the engine computes it.
std::vector<double> face_areas(const Mesh& mesh);

/// Length of the diagonal of the axis-aligned bounding box (0 for no vertices).
double bounding_box_diagonal(const Mesh& mesh);

}  // namespace hvsa
