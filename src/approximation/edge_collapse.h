// Greedy quadric edge collapse on flat arrays [GH97], optionally bound to a
// partition into regions (paper §4): the engine behind hvsa::simplify_qem and
// hvsa::remesh.
#pragma once
#include <Eigen/Core>
#include <array>
#include <cstddef>
#include <functional>
#include <vector>

#include "approximation/quadric.h"
#include "hvsa/mesh.h"

namespace hvsa::detail {

struct CollapseOptions {
  /// Stop at or below this many triangles (0: as far as allowed).
  std::size_t target_faces = 0;
  /// Region id per triangle of the mesh; empty: no structure (plain QEM).
  std::vector<int> regions;
  /// Face planes weighted by the face's area, border planes by the squared
  /// edge length; false: every plane weighs 1 (Garland–Heckbert's classic
  /// quadrics, which give small faces, where tessellators put detail, more say).
  bool area_weights = false;
  /// Weight of the constraint planes through mesh-border and non-manifold
  /// edges (perpendicular to their faces), against a face plane's (times
  /// the squared edge length with area_weights): how strongly a border
  /// keeps its place [GH97 §6.1].
  double border_weight = 100;
  /// The same through region-boundary edges, so that a boundary vertex stays
  /// on the curve where its regions meet. Only with regions.
  double region_boundary_weight = 0;
  /// Priority factor F (paper §4) of a collapse that moves a region-boundary
  /// vertex, and of one that moves a vertex into an anchor when
  /// `factor_of_either_vertex`. 1 inside a region.
  double boundary_factor = 1;
  double anchor_factor = 1;
  /// A collapse into an anchor leaves it where it is (the paper's anchors
  /// never move); false: the anchor goes to the quadric's minimiser.
  bool pin_anchors = true;
  /// The same for a collapse of an interior vertex into a boundary vertex.
  bool pin_boundaries = false;
  /// F from the higher status of both ends (the paper's wording) rather than
  /// of the vertex that moves.
  bool factor_of_either_vertex = false;
  /// Optional: moves a free collapse's optimum, given the regions (1, or 2 on
  /// a region boundary) of the vertex it makes, in the mesh's coordinates.
  /// Called from several threads
  /// at once: it must not modify shared state. Kept only when it does not
  /// raise the quadric error by more than `placement_slack` times.
  std::function<Eigen::Vector3d(const int* regions, int count, const Eigen::Vector3d& x)> place = {};
  double placement_slack = 4;
  /// Smallest cosine allowed between a triangle's normal before and after a
  /// collapse (0: no triangle turns by more than 90 degrees).
  double min_normal_cosine = 0;
  /// When no collapse is left that keeps the structure before the target,
  /// the rules give way (false: the decimation stops there).
  bool relax_for_target = true;
  /// Called now and then with the current triangle count.
  std::function<void(std::size_t faces)> progress = {};
};

struct CollapseResult {
  std::vector<Eigen::Vector3d> positions;
  std::vector<std::array<int, 3>> triangles;
  std::vector<int> regions;  ///< per triangle (empty without structure)
  std::size_t collapses = 0;
  bool target_reached = false;
  /// The structure rules were dropped to reach the target, and collapses
  /// were made without them (only when no allowed collapse was left while
  /// the rules held, and the target is not 0).
  bool structure_relaxed = false;
  std::size_t anchors = 0;  ///< anchor vertices of the input under the rules
  /// Per output vertex: the sum of the quadrics of the input vertices merged
  /// into it, in the frame centred on `centre` (quadrics lose digits far
  /// from the origin).
  std::vector<Quadric> quadrics;
  Eigen::Vector3d centre = Eigen::Vector3d::Zero();
  /// Per output vertex: the decimator's vertex it is (the input's index).
  std::vector<int> source_vertex;
};

/// Decimates `mesh` by edge collapse in order of least quadric error (face
/// planes, plus border constraint planes), each new vertex
/// at the quadric's minimiser nearest to the edge midpoint. Refused: collapses
/// that would make the surface non-manifold, pinch a border, close a
/// tetrahedron, remove a component's last triangle, turn a triangle by more
/// than allowed or make one of (nearly) zero area. With regions, the
/// structure rules of hvsa::remesh hold (remesh.h). Triangles with a repeated
/// vertex and exact duplicates are dropped first; the coordinates are
/// processed relative to the bounding-box centre (precision of the quadrics).
CollapseResult collapse_edges(const Mesh& mesh, const CollapseOptions& options);

/// The decimator's flat arrays index triangles' corners with 32 bits.
/// \throw InputError naming `what` when the mesh is invalid or too large.
void check_collapse_size(const Mesh& mesh, const char* what);

/// The decimator's triangle count as the fraction of the way to the target.
std::function<void(std::size_t)> collapse_progress(std::size_t start, std::size_t target,
                                                   std::function<void(double)> report);

}  // namespace hvsa::detail
