// A band's seam through the inside of its region: where the region's loops
// are ragged, a straight seam in the surface's parameters crosses them, and
// a path along the region's own edges cannot.
#pragma once
#include <gp_Pnt2d.hxx>
#include <span>
#include <vector>

#include "hvsa/mesh.h"
#include "region_boundary.h"
#include "step_surface.h"

namespace hvsa::step_export {

/// The mesh vertices, a first and b last, of a shortest path (by edge
/// length) over the edges of `triangles` that meets no vertex marked in
/// `avoid` (per mesh vertex) but a and b; empty when there is none.
std::vector<int> inner_path(const Mesh& mesh, std::span<const int> triangles, int a, int b,
                            const std::vector<char>& avoid);

/// The points of a path from mesh vertex a to b through the inside of
/// `triangles`: a, then the centroids of a shortest chain of triangles that
/// share edges (by centroid distance), from one around a to one around b,
/// with the midpoints of the edges between them, then b; empty when there
/// is none. It meets the region's boundary only at a and b.
std::vector<Eigen::Vector3d> through_triangles(const Mesh& mesh, std::span<const int> triangles, int a, int b);

/// The pcurve of a band's seam from its boundary vertex ia, at parameters
/// `from`, to ib at `to`: through the parameters of the inner_path between
/// them that avoids every vertex of the region's boundary (or, when there is
/// none, of the path through_triangles), unwrapped along
/// it from `from`; straight, {from, to}, when there is no such path or it
/// comes to another period of `to`.
std::vector<gp_Pnt2d> inner_seam(const Mesh& mesh, const FramedSurface& surface, const RegionBoundary& boundary,
                                 std::span<const int> triangles, int ia, int ib, gp_Pnt2d from, gp_Pnt2d to);

}  // namespace hvsa::step_export
