// Face adjacency across shared edges, in compressed rows. At a non-manifold
// edge every face of the edge is a neighbour of every other.
#pragma once
#include <array>
#include <span>
#include <vector>

namespace hvsa::detail {

struct FaceAdjacency {
  std::vector<int> offsets;     ///< #F+1
  std::vector<int> neighbours;  ///< neighbours of f: [offsets[f], offsets[f+1])

  std::span<const int> of(int f) const {
    return {neighbours.data() + offsets[f], neighbours.data() + offsets[f + 1]};
  }
};

FaceAdjacency build_face_adjacency(const std::vector<std::array<int, 3>>& triangles);

/// Connected components through the adjacency: component id per face, ids in
/// order of their smallest face. Returns the number of components.
int label_components(const FaceAdjacency& adjacency, std::vector<int>& component);

}  // namespace hvsa::detail
