// A band's seam through the inside of its region: where the region's loops
// are ragged, a straight seam in the surface's parameters crosses them, and
// a path along the region's own edges cannot. Pure mesh topology.
#pragma once
#include <span>
#include <vector>

#include "hvsa/mesh.h"

namespace hvsa::step_export {

/// The mesh vertices, a first and b last, of a shortest path (by edge
/// length) over the edges of `triangles` that meets no vertex marked in
/// `avoid` (per mesh vertex) but a and b; empty when there is none.
std::vector<int> inner_path(const Mesh& mesh, std::span<const int> triangles, int a, int b,
                            const std::vector<char>& avoid);

}  // namespace hvsa::step_export
