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

/// Length of the diagonal of the axis-aligned bounding box of the vertices
/// the triangles use (of all vertices when there is no triangle; 0 for none).
double bounding_box_diagonal(const Mesh& mesh);

/// What is unusual in a mesh. All of it is accepted (see Mesh); it is
/// counted so that the user hears of it: a duplicated triangle weighs twice
/// in every fit, and a non-manifold edge stops a region's boundary from
/// trimming its STEP face.
struct MeshDefects {
  std::size_t repeated_vertex_triangles = 0;  ///< a triangle naming one vertex twice
  /// Distinct vertices but no area: below 1e-12 of the squared bounding-box diagonal.
  std::size_t zero_area_triangles = 0;
  std::size_t duplicate_triangles = 0;  ///< the same three vertices as an earlier triangle, in any order
  std::size_t non_manifold_edges = 0;   ///< edges of three or more triangles
  std::size_t border_edges = 0;         ///< edges of one triangle: an open mesh (not a defect)

  /// A defect other than borders.
  bool any() const {
    return repeated_vertex_triangles + zero_area_triangles + duplicate_triangles + non_manifold_edges > 0;
  }
};

/// Counts them, in O(F log F).
MeshDefects mesh_defects(const Mesh& mesh);

}  // namespace hvsa
