// Coarse triangle meshes: plain Garland–Heckbert QEM decimation, and the
// paper's structure-preserving remeshing (§4), both by hvsa's own quadric
// edge collapse on flat arrays.
#pragma once
#include <cstddef>
#include <functional>
#include <string>
#include <vector>

#include "hvsa/approximate.h"
#include "hvsa/mesh.h"

namespace hvsa {

/// Which mesh is decimated: the input, or the input with its vertices
/// projected onto their proxies (project_vertices). The paper does not say.
enum class RemeshSource { Input, Projected };

/// Where a collapse puts the vertex it makes. Quadric: the QEM optimum (the
/// paper). OnProxies: that optimum moved onto the region's proxy (onto both
/// proxies on a region boundary) when that costs at most 4 times its quadric
/// error, so that a poor proxy cannot pull the mesh off the input.
enum class RemeshPlacement { Quadric, OnProxies };

/// What the remesher is told while it runs.
struct RemeshProgress {
  std::string phase;  ///< "collapse", "fit" or "self-intersection check"
  double fraction = 0;  ///< of the phase, 0..1
};

struct RemeshOptions {
  /// Stop at or below this many triangles (0: as far as the rules allow).
  std::size_t target_faces = 0;
  RemeshSource source = RemeshSource::Input;
  RemeshPlacement placement = RemeshPlacement::Quadric;
  /// Priority factor F (paper §4) of a collapse that moves a region-boundary
  /// vertex along its boundary; 1 inside a region. The paper: 100.
  double boundary_factor = 1;
  /// F of a collapse into an anchor when `factor_of_either_vertex` (paper:
  /// 1000); anchors themselves never move.
  double anchor_factor = 1;
  /// F from the higher status of the edge's two ends (the paper's wording)
  /// instead of the vertex that moves.
  bool factor_of_either_vertex = false;
  /// Weight of the constraint planes that hold region-boundary vertices on
  /// the curve where their regions meet, against 1 for a face plane (0:
  /// none; without them a boundary vertex moves only where its quadric pins
  /// it, from its own place).
  double boundary_weight = 0;
  /// A collapse into an anchor leaves the anchor where it is (the paper);
  /// the fit after decimation may still move it along the surface.
  bool pin_anchors = true;
  /// A collapse of an interior vertex into a region-boundary vertex leaves
  /// the boundary vertex where it is (the paper); false: it moves to the
  /// quadric's minimiser, which measured lower errors.
  bool pin_boundaries = false;
  /// Rounds of fitting the coarse vertices to the input after decimation:
  /// least squares of the distances, both ways, between the input and the
  /// coarse triangles of the same region; a step that would fold a triangle
  /// or raise the largest distance is damped or refused. 0: none.
  int fit_rounds = 8;
  /// The fit minimises the sum of distance^fit_power (2: least squares;
  /// higher weighs the largest distances more, by reweighting). >= 2.
  double fit_power = 4;
  /// Called now and then; may be empty. The library never prints.
  std::function<void(const RemeshProgress&)> progress;

  /// The paper's variant: F = 1 / 100 / 1000 of either end, QEM placement,
  /// pinned higher-status vertices, no boundary planes, no fitting.
  static RemeshOptions paper(std::size_t target_faces);
};

struct RemeshResult {
  Mesh mesh;                     ///< the coarse mesh (source_face empty)
  std::vector<int> face_region;  ///< region id per coarse triangle
  std::size_t anchors = 0;       ///< anchor vertices in the input
  std::size_t collapses = 0;
  bool target_reached = false;   ///< false when no allowed collapse was left
  /// The structure rules had to give way to reach the target (the rules
  /// allowed no further collapse): boundaries may then be cut.
  bool structure_relaxed = false;
  int fit_rounds = 0;            ///< fitting rounds run
  /// Triangles that cross another one (CGAL's test; the fit undoes its own,
  /// a collapse can still make one far from where it checks folds): 0 is
  /// the rule, and the report says when it is not.
  std::size_t self_intersecting = 0;
};

/// Structure-preserving remeshing of `mesh` partitioned by `result` (paper
/// §4): quadric edge collapse whose cost is the Garland–Heckbert error
/// against the input's face planes (times F), so that the input, not the
/// proxies, decides where vertices go. The structure holds: every coarse
/// triangle lies in one region; anchors (vertices of three or more regions,
/// or where a region boundary meets the mesh border) stay vertices; a vertex
/// inside a region may move anywhere, a boundary vertex only along its
/// boundary; a collapse into a vertex of higher status keeps that vertex's
/// status (an anchor stays where it is: pin_anchors, pin_boundaries).
/// Collapses that fold a triangle, make one of zero area or break the
/// manifold are refused. Then `fit_rounds` rounds fit the vertices
/// to the input. With target_faces 0 the rules decide where to stop; with a
/// target they give way (structure_relaxed) only when nothing they allow is
/// left above it. \throw InputError when result does not match mesh or the
/// mesh is invalid; UsageError for options out of range.
RemeshResult remesh(const Mesh& mesh, const Result& result, const RemeshOptions& options);

/// Classic Garland–Heckbert QEM [GH97] (the baseline): face-plane quadrics
/// of weight 1, constraint planes at borders (weight 100), each vertex at
/// the quadric's minimiser nearest to the edge midpoint (the best of the
/// ends and the midpoint when that is worse),
/// collapses that fold a triangle or break the manifold refused. Stops at or
/// below `target_faces` triangles, or when no allowed collapse is left.
/// `progress` (may be empty) is told the fraction done. \throw InputError
/// when the mesh is invalid (see validate).
Mesh simplify_qem(const Mesh& mesh, std::size_t target_faces,
                  const std::function<void(double)>& progress = {});

}  // namespace hvsa
