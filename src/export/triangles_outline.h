// The outline of a region's triangles in its surface's parameters: the
// face a region gets when its own boundary cannot trim it because the
// triangles fold over each other there (a plane region spread over the walls
// of a bore, whose boundary runs out along the wall and back). The union of
// the triangles in (u, v) is what the region covers on the surface, folds
// counted once. Plain arrays in and out: CGAL's exact kernel and
// OpenCASCADE's headers do not mix in one translation unit (both define
// Handle).
#pragma once
#include <Eigen/Core>
#include <span>
#include <string>
#include <vector>

namespace hvsa::step_export {

struct TrianglesOutline {
  /// Closed polylines, the first point not repeated: the outer one
  /// anticlockwise, then the holes clockwise.
  std::vector<std::vector<Eigen::Vector2d>> loops;
  /// Of the union's parts, the share of its area the one returned holds
  /// (a face has one outer loop; the others are left out).
  double kept_share = 0;
  std::string problem;  ///< non-empty: no outline (loops empty)
};

/// The largest part, with its holes, of the union of the triangles whose
/// corners are `corners` (three per triangle, either orientation); a
/// triangle of zero area adds nothing. Exact (CGAL's Polygon_set_2 on the
/// exact kernel): a fold's triangles cross each other along nearly parallel
/// edges, which inexact intersections would tear.
TrianglesOutline triangles_outline(std::span<const Eigen::Vector2d> corners);

}  // namespace hvsa::step_export
