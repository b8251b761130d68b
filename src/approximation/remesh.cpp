// Structure-preserving remeshing (paper §4) and classic QEM, both on the
// flat-array edge collapse of edge_collapse.h; the remesh then fits the
// coarse vertices to the input (fit_to_input.h).
#include "hvsa/remesh.h"

#include <algorithm>
#include <cmath>
#include <string>

#include "approximation/block_collapse.h"
#include "approximation/edge_collapse.h"
#include "approximation/fit_to_input.h"
#include "approximation/self_intersection.h"
#include "hvsa/errors.h"
#include "hvsa/projection.h"
#include "hvsa/proxy.h"

namespace hvsa {
namespace {

/// A point near x on both proxies: averaged projections, which converge to
/// the nearest point of their intersection when the proxies cross at a clear
/// angle. Where they are nearly tangent their intersection may lie far away
/// although both pass close to x; then one averaged projection is taken.
Eigen::Vector3d onto_both(const Proxy& a, const Proxy& b, const Eigen::Vector3d& x) {
  const Eigen::Vector3d once = 0.5 * (project(a, x) + project(b, x));
  const double reach = std::max(std::abs(signed_distance(a, x)), std::abs(signed_distance(b, x)));
  Eigen::Vector3d y = once;
  for (int it = 0; it < 50; ++it) {
    const Eigen::Vector3d next = 0.5 * (project(a, y) + project(b, y));
    const double step = (next - y).norm();
    y = next;
    if (step <= 1e-12 * (1.0 + y.norm())) break;
  }
  if (y.allFinite() && (y - x).norm() <= 3 * reach) return y;
  return once.allFinite() ? once : x;
}

}  // namespace

RemeshOptions RemeshOptions::paper(std::size_t target_faces) {
  RemeshOptions o;
  o.target_faces = target_faces;
  o.placement = RemeshPlacement::Quadric;
  o.boundary_factor = 100;
  o.anchor_factor = 1000;
  o.factor_of_either_vertex = true;
  o.boundary_weight = 0;
  o.pin_anchors = true;
  o.pin_boundaries = true;
  o.fit_rounds = 0;
  return o;
}


RemeshResult remesh(const Mesh& mesh, const Result& result, const RemeshOptions& options) {
  detail::check_collapse_size(mesh, "remesh");
  if (result.labels.size() != mesh.num_faces())
    throw InputError("remesh: " + std::to_string(result.labels.size()) + " labels for " +
                     std::to_string(mesh.num_faces()) + " triangles");
  for (int r : result.labels)
    if (r < 0 || r >= int(result.regions.size()))
      throw InputError("remesh: label " + std::to_string(r) + " names no region");
  if (!(options.boundary_factor > 0) || !(options.anchor_factor > 0) || !(options.boundary_weight >= 0) ||
      options.fit_rounds < 0 || !(options.fit_power >= 2 && options.fit_power <= 64))
    throw UsageError(
        "remesh: factors must be positive, the boundary weight and fit rounds non-negative, the fit "
        "power in [2, 64]");
  const Mesh source = options.source == RemeshSource::Projected ? project_vertices(mesh, result) : mesh;

  detail::CollapseOptions co{.target_faces = options.target_faces,
                             .regions = result.labels,
                             .region_boundary_weight = options.boundary_weight,
                             .boundary_factor = options.boundary_factor,
                             .anchor_factor = options.anchor_factor,
                             .pin_anchors = options.pin_anchors,
                             .pin_boundaries = options.pin_boundaries,
                             .factor_of_either_vertex = options.factor_of_either_vertex};
  if (options.placement == RemeshPlacement::OnProxies)
    co.place = [&result](const int* ids, int count, const Eigen::Vector3d& x) {
      const Proxy& a = result.regions[ids[0]].proxy;
      return count >= 2 ? onto_both(a, result.regions[ids[1]].proxy, x) : project(a, x);
    };
  if (options.progress)
    co.progress = detail::collapse_progress(source.num_faces(), options.target_faces,
                                    [&](double f) { options.progress({"collapse", f}); });
  // From 200K triangles the regions are decimated side by side first
  // (block_collapse.h): each region is the natural block, its boundary
  // locked.
  constexpr std::size_t kBlocksFrom = 200'000;
  const std::size_t n = source.num_faces();
  const std::size_t first_stage = detail::first_stage_faces(n, options.target_faces, 16);
  detail::CollapseResult c =
      n >= kBlocksFrom && 2 * first_stage <= n
          ? detail::collapse_edges_in_blocks(source, co, result.labels, int(result.regions.size()), first_stage)
          : detail::collapse_edges(source, co);

  RemeshResult out;
  out.anchors = c.anchors;
  out.collapses = c.collapses;
  out.target_reached = c.target_reached;
  out.structure_relaxed = c.structure_relaxed;
  detail::CoarseMesh coarse{std::move(c.positions), std::move(c.triangles), std::move(c.regions)};
  if (options.fit_rounds > 0) {
    detail::FitToInputOptions fo;
    fo.rounds = options.fit_rounds;
    fo.power = options.fit_power;
    if (options.progress) {
      fo.progress = [&](double f) { options.progress({"fit", f}); };
      options.progress({"fit", 0});  // its search tree of the input first
    }
    const std::vector<Eigen::Vector3d> decimated = coarse.positions;
    // Against the input itself, whichever mesh was decimated.
    out.fit_rounds = detail::fit_to_input(coarse, mesh, result.labels, c.quadrics, c.centre, fo);
    // The fit checks folds locally; where it made two triangles cross, their
    // vertices go back to where the decimation put them.
    for (int pass = 0; pass < 8; ++pass) {
      bool moved_back = false;
      for (int t : detail::self_intersecting_triangles(coarse.positions, coarse.triangles))
        for (int v : coarse.triangles[t])
          if (coarse.positions[v] != decimated[v]) coarse.positions[v] = decimated[v], moved_back = true;
      if (!moved_back) break;
    }
  }
  if (options.progress) options.progress({"self-intersection check", 1});
  out.self_intersecting = detail::self_intersecting_triangles(coarse.positions, coarse.triangles).size();
  out.mesh.positions = std::move(coarse.positions);
  out.mesh.triangles = std::move(coarse.triangles);
  out.face_region = std::move(coarse.regions);
  return out;
}


}  // namespace hvsa
