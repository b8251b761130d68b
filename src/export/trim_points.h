// Which boundary points a trimming curve keeps (Douglas-Peucker within the
// trim tolerance): a fine mesh's region boundary has thousands of collinear
// or zigzagging points, and each one costs the B-rep check and every reader
// of the file.
#pragma once
#include <gp_Pnt.hxx>
#include <vector>

#include "hvsa/mesh.h"
#include "region_boundary.h"

namespace hvsa::step_export {

/// Indices (ascending) of the points of the polyline `p` to keep: its ends,
/// and every point farther than `trim_tolerance` (a length) from the chord
/// between the points kept around it. A chain keeps at least one point
/// besides its ends, and a closed one (`closed`: first point = last) two, so
/// that no loop or pair of chains between the same corners collapses.
std::vector<int> kept_points(const std::vector<gp_Pnt>& p, bool closed, double trim_tolerance);

/// The trim tolerance at each mesh vertex (0 off the region boundaries).
/// A region's boundary runs along mesh edges, so it is known only to within
/// about half an edge: on a fine or noisy mesh it zigzags by that much, and
/// keeping every zigzag costs the B-rep check (a wire's self-intersection
/// test grows with its points) and the file. A region's tolerance is
/// `edge_fraction` times the median length of its boundary edges, but at
/// most twice the boundary's typical zigzag (the median of the third
/// differences of its points across their chord, over 8: a boundary along a
/// smooth feature line, as on a clean CAD mesh, has no zigzag to drop and
/// keeps its shape), and at most a tenth of
/// the region's area over its boundary length (the curve moves the area by
/// at most that tolerance per unit of boundary: a thin strip stays a strip);
/// never below `floor` (a length). A vertex takes the least tolerance of the
/// regions whose boundary passes through it, so the chain two regions share
/// is simplified for the more demanding one.
std::vector<double> boundary_trim_tolerances(const Mesh& mesh, const std::vector<RegionBoundary>& boundaries,
                                             const std::vector<double>& region_area, double floor,
                                             double edge_fraction);

}  // namespace hvsa::step_export
