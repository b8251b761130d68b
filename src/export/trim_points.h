// Which boundary points a trimming curve keeps (Douglas-Peucker within the
// trim tolerance): a fine mesh's region boundary has thousands of collinear
// or zigzagging points, and each one costs the B-rep check and every reader
// of the file.
#pragma once
#include <gp_Pnt.hxx>
#include <vector>

namespace hvsa::step_export {

/// Indices (ascending) of the points of the polyline `p` to keep: its ends,
/// and every point farther than `trim_tolerance` (a length) from the chord
/// between the points kept around it. A chain keeps at least one point
/// besides its ends, and a closed one (`closed`: first point = last) two, so
/// that no loop or pair of chains between the same corners collapses.
std::vector<int> kept_points(const std::vector<gp_Pnt>& p, bool closed, double trim_tolerance);

}  // namespace hvsa::step_export
