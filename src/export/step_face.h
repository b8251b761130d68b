// One region's B-rep face: its surface trimmed by its boundary loops, the
// loops projected to the surface's parameters and unwrapped across seams;
// bounded by the region's parameter box where trimming is not possible.
#pragma once
#include <TopoDS_Face.hxx>
#include <string>
#include <vector>

#include "hvsa/mesh.h"
#include "region_boundary.h"
#include "step_surface.h"

namespace hvsa::step_export {

struct RegionFace {
  TopoDS_Face face;
  bool trimmed = false;
  std::string problem;  ///< why it is bounded by its parameter box
  double edge_tolerance = 0;
};

/// `outward` is +1 when the region's outward normal is the surface's normal
/// (∂u × ∂v), −1 when opposite; the face is reversed then. `vertices` are
/// the region's mesh vertex ids (for the parameter box).
RegionFace region_face(const Mesh& mesh, const FramedSurface& surface, const RegionBoundary& boundary,
                       const std::vector<int>& vertices, int outward, double diagonal);

}  // namespace hvsa::step_export
