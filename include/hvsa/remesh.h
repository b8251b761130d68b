// Coarse triangle meshes: plain Garland–Heckbert QEM decimation, and the
// paper's structure-weighted remeshing (§4), both by CGAL's edge collapse.
#pragma once
#include <cstddef>
#include <vector>

#include "hvsa/approximate.h"
#include "hvsa/mesh.h"

namespace hvsa {

/// Which mesh is decimated: the input, or the input with its vertices
/// projected onto their proxies (project_vertices). The paper does not say.
enum class RemeshSource { Input, Projected };

/// Where a collapsed edge's vertex goes. Quadric: the QEM optimum (the
/// paper). OnProxies: the QEM optimum moved onto the region's proxy, onto the
/// intersection of both proxies on a region boundary.
enum class RemeshPlacement { Quadric, OnProxies };

/// Whose status sets F: the vertex the collapse moves (a collapse into an
/// anchor costs 1 for an interior vertex), or the higher of both ends (the
/// paper's wording read literally).
enum class RemeshWeighting { MovedVertex, EitherVertex };

/// What a collapse costs before F. Quadric: the Garland–Heckbert error of the
/// decimated mesh's quadrics (the paper). ProxyDeviation: the larger of the
/// largest distance of the triangles around the new vertex (corners, edge
/// midpoints, centroids) from the proxies of their regions, and the distance
/// of the edge's two old positions from those triangles (the other direction
/// of Hausdorff), squared: the proxies are exact surfaces, so this is the
/// error the collapse makes where they fit.
/// Combined: the larger of ProxyDeviation and the quadric error turned into
/// a mean squared distance (divided by the quadric's weight), so that a
/// region its proxy fits poorly is still measured against the input.
enum class RemeshCost { Quadric, ProxyDeviation, Combined };

struct RemeshOptions {
  std::size_t target_faces = 0;  ///< stop at or below this many triangles (0: as far as allowed)
  RemeshSource source = RemeshSource::Input;
  RemeshPlacement placement = RemeshPlacement::OnProxies;
  /// Priority factor F of a collapse that moves a boundary vertex (along its
  /// boundary); 1 inside a region. The paper uses 100 to keep boundaries
  /// until the end; here the collapse rules keep them anyway, and 100 made
  /// the coarse meshes worse (bench/RESULTS.md, remesher variants), since it
  /// strips curved regions of their inner vertices first.
  double boundary_factor = 1;
  /// F of a collapse into an anchor under EitherVertex weighting (paper:
  /// 1000); anchors themselves never move.
  double anchor_factor = 1000;
  RemeshWeighting weighting = RemeshWeighting::MovedVertex;
  RemeshCost cost = RemeshCost::Combined;
};

struct RemeshResult {
  Mesh mesh;                     ///< the coarse mesh (source_face empty)
  std::vector<int> face_region;  ///< region id per coarse triangle
  std::size_t anchors = 0;       ///< anchor vertices in the input
  std::size_t collapses = 0;
  bool target_reached = false;   ///< false when no allowed collapse was left
};

/// Structure-weighted QEM remeshing of `mesh` partitioned by `result`:
/// Garland–Heckbert edge collapse (triangle quadrics) whose priority is the
/// quadric error times F. Anchors (vertices on the boundary of three or more
/// regions, or where a region boundary meets the mesh border) never move. Collapses stay inside the structure: a vertex
/// inside a region may move anywhere, a boundary vertex only along its
/// boundary, and a collapse into a vertex of higher status puts the new
/// vertex there. Collapses that flip a triangle's normal or would break the
/// manifold are refused. Non-manifold input is split at its non-manifold
/// vertices first. \throw InputError when result does not match mesh.
RemeshResult remesh(const Mesh& mesh, const Result& result, const RemeshOptions& options);

/// Plain Garland–Heckbert QEM (the baseline): the same edge collapse with
/// triangle quadrics, border edges kept by CGAL's boundary quadrics, normal
/// flips refused; nothing else constrained.
Mesh simplify_qem(const Mesh& mesh, std::size_t target_faces);

}  // namespace hvsa
