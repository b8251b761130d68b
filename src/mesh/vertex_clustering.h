// A coarse copy of a large mesh by vertex clustering with quadric
// representatives (Rossignac & Borrel 1993; Lindstrom 2000): the vertices in
// one cell of a uniform grid become one vertex, placed where the planes of
// their faces meet best, and a triangle survives when its three vertices
// land in three cells. One pass over the faces, no priority queue: a
// million triangles in well under a second, where edge collapse takes ten.
// Sharp edges and corners stay (the quadric puts the vertex on them); detail
// smaller than a cell is lost, and the copy may be non-manifold.
#pragma once
#include <cstddef>
#include <span>
#include <vector>

#include "hvsa/mesh.h"

namespace hvsa::detail {

struct ClusteredMesh {
  Mesh mesh;
  /// Per coarse triangle: the first input triangle that maps onto it.
  std::vector<int> source_face;
  double cell_size = 0;
};

/// About `target_faces` triangles. Vertices are clustered per connected
/// component (`component`, per input face), so parts never merge; a part
/// smaller than a cell may vanish.
ClusteredMesh cluster_vertices(const Mesh& mesh, std::span<const int> component, std::size_t target_faces);

}  // namespace hvsa::detail
