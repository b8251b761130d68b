// The points measure_distance queries on a surface: its vertices, its edge
// midpoints and points spread over its faces by area (see distance.cpp for
// the rules), in the surface's local frame.
#pragma once

#include <array>
#include <cstdint>
#include <vector>

#include "hvsa/mesh.h"
#include "mesh/face_data.h"

namespace hvsa::detail {

/// One surface in the frame FaceData would give it (the same areas bit for
/// bit), and its faces of positive area: only what sampling and
/// closest-point queries read (at 10^6 faces the full FaceData of two
/// surfaces was 300 MB of the error measurement).
struct Surface {
  struct Geometry : CentredGeometry {
    std::vector<std::array<int, 3>> triangles;  ///< #F vertex indices
  } data;
  std::vector<int> faces;  ///< indices of the faces of positive area

  /// \throw InputError when no face has positive area.
  explicit Surface(const Mesh& mesh);
  const Eigen::Vector3d& corner(int f, int k) const { return data.positions[data.triangles[f][k]]; }
};

struct Samples {
  std::vector<Eigen::Vector3d> points;
  std::size_t first_area_sample = 0;  ///< points before it are vertices and edge midpoints
  /// Per point before first_area_sample, the mesh vertices it comes from:
  /// {v, v} for vertex v, {u, v} (u < v) for the midpoint of edge uv.
  std::vector<std::array<int, 2>> source;
  /// Per area sample (point first_area_sample + i): its face and the point's
  /// coordinates (u, v) there, corner 0 + u (corner 1 - corner 0) + v (corner 2
  /// - corner 0).
  std::vector<int> face;
  std::vector<std::array<double, 2>> uv;
};

/// The vertices of the surface's faces of positive area, then (when `count`
/// is 0 or they are at most `count`) the midpoints of those faces' edges,
/// then `count` area samples from `seed` and `which` (the surface's number).
Samples sample(const Surface& s, std::size_t count, std::uint64_t seed, std::uint64_t which);

}  // namespace hvsa::detail
