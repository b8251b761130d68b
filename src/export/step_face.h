// One region's B-rep face: its surface trimmed by its boundary loops, the
// loops projected to the surface's parameters and unwrapped across seams;
// bounded by the region's parameter box where trimming is not possible.
#pragma once
#include <TopoDS_Edge.hxx>
#include <TopoDS_Face.hxx>
#include <TopoDS_Vertex.hxx>
#include <map>
#include <span>
#include <string>
#include <vector>

#include "hvsa/mesh.h"
#include "region_boundary.h"
#include "step_surface.h"

namespace hvsa::step_export {

/// The edges and vertices of all faces: a chain two regions share is one
/// edge with a pcurve on each face's surface, so the faces meet exactly.
struct SharedTopology {
  /// A chain's edges: its kept points cut into pieces of at most
  /// kSpansPerEdge spans each (OpenCASCADE's wire check intersects a
  /// polyline pcurve span by span with every span of itself and of each
  /// overlapping edge: quadratic in a long edge's points).
  struct Edge {
    std::vector<TopoDS_Edge> pieces;
    std::vector<double> tolerance;  ///< per piece
    std::vector<double> knots;      ///< chord length at each point kept
    std::vector<int> kept;          ///< the chain's points kept (indices after dropping repeats)
  };
  static constexpr int kSpansPerEdge = 8;
  std::map<std::vector<int>, Edge> edges;  ///< by the chain's vertices, smaller direction first
  std::map<int, TopoDS_Vertex> vertices;   ///< by mesh vertex id
  /// Per mesh vertex, the trim tolerance of the chains through it
  /// (boundary_trim_tolerances); empty: the face's trim_tolerance everywhere.
  std::vector<double> trim_tolerance;
  /// The edges the face being made added (removed again when it fails).
  std::vector<std::vector<int>> made;
  /// The neighbours' edges it put a pcurve on (taken off again when it fails).
  std::vector<TopoDS_Edge> touched;
};

struct RegionFace {
  TopoDS_Face face;
  bool trimmed = false;
  /// Not trimmed, but bounded by the outline of its triangles on the
  /// surface (triangles_outline): `problem` says why the boundary failed.
  bool outlined = false;
  double outline_share = 0;  ///< of the outline's area, in the face (TrianglesOutline::kept_share)
  std::string problem;  ///< why it is bounded by its parameter box or outline
  double edge_tolerance = 0;
};

/// `outward` is +1 when the region's outward normal is the surface's normal
/// (∂u × ∂v), −1 when opposite; the face is reversed then. `vertices` are
/// the region's mesh vertex ids (for the parameter box), `triangles` its
/// triangles (a band's seam may run along their edges). `shared` holds the
/// edges and vertices of the faces made before: a chain this region shares
/// with one of them gets its pcurve on this surface added, used reversed.
/// The edges keep the chain's vertices that are farther than
/// `trim_tolerance` (a length) from the polyline through the others.
/// A non-empty `refused` (why) skips the trim: the face is bounded by its
/// outline or its parameter box, `refused` its problem.
RegionFace region_face(const Mesh& mesh, const FramedSurface& surface, const RegionBoundary& boundary,
                       std::span<const int> triangles, const std::vector<int>& vertices, int outward,
                       double diagonal, double trim_tolerance, SharedTopology& shared,
                       const std::string& refused = {});

}  // namespace hvsa::step_export
