// The boundary loops of every region of a labelled triangle mesh, cut into
// chains at corners, so that two regions see the same chains (reversed).
// Pure mesh topology: no OpenCASCADE here.
#pragma once
#include <string>
#include <vector>

#include "hvsa/mesh.h"

namespace hvsa::step_export {

/// A run of boundary vertices between two corners (or a whole loop without
/// corners, first == last, starting at its smallest vertex id).
struct Chain {
  std::vector<int> vertices;  ///< mesh vertex ids, region on the left
};

/// A closed boundary loop: its chains in order, each starting where the
/// previous one ends.
struct Loop {
  std::vector<Chain> chains;
};

struct RegionBoundary {
  std::vector<Loop> loops;
  std::string problem;  ///< non-empty: the loops are unusable (non-manifold edge, ...)
  /// No loop: each edge of the region's triangles joins two of them (a
  /// closed component, all in the region).
  bool closed = false;
};

/// One entry per region id 0..k-1. A corner is a vertex with other than two
/// region-boundary edges around it, which every region around it agrees on.
std::vector<RegionBoundary> region_boundaries(const Mesh& mesh, const std::vector<int>& labels, int k);

}  // namespace hvsa::step_export
