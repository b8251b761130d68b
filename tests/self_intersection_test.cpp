// The global self-intersection check behind report.json's
// self_intersecting_triangles (approximation/self_intersection.h): it reports
// triangles that cross, and nothing for triangles that only touch.
#include <gtest/gtest.h>

#include <array>
#include <vector>

#include "approximation/self_intersection.h"

namespace hvsa::detail {
namespace {

using Eigen::Vector3d;

// Two coplanar triangles of OpenCASCADE's sample shape.stl (a facet strip of
// a cylinder) that meet at one vertex, with collinear edges through it.
// With inexact predicates (CGAL::Simple_cartesian<double>) CGAL reported
// them as crossing.
TEST(SelfIntersection, CoplanarTrianglesMeetingAtAVertexDoNotCross) {
  const std::vector<Vector3d> p = {
      {-79.93313999999998, -13.10317, -106.0714}, {-79.93313999999998, -13.10317, -118.9286},
      {-81, 0, -67.5}, {-79.93313999999998, -13.10317, -131.78569999999999}, {-81, 0, -157.5}};
  const std::vector<std::array<int, 3>> t = {{0, 1, 2}, {3, 4, 1}};
  EXPECT_TRUE(self_intersecting_triangles(p, t).empty());
}

// A triangle pierced by another that shares no vertex with it: both are
// reported, and a third triangle away from them is not.
TEST(SelfIntersection, CrossingTrianglesAreReportedAndOthersAreNot) {
  const std::vector<Vector3d> p = {{0, 0, 0}, {1, 0, 0}, {0, 1, 0},                 // in z = 0
                                   {0.2, 0.2, -0.5}, {0.3, 0.2, 0.5}, {0.2, 0.3, 0.5},  // through it
                                   {5, 5, 5}, {6, 5, 5}, {5, 6, 5}};                 // far away
  const std::vector<std::array<int, 3>> t = {{0, 1, 2}, {3, 4, 5}, {6, 7, 8}};
  EXPECT_EQ(self_intersecting_triangles(p, t), (std::vector<int>{0, 1}));
}

// Two triangles on one plane that overlap without sharing a vertex cross.
TEST(SelfIntersection, OverlappingCoplanarTrianglesCross) {
  const std::vector<Vector3d> p = {{0, 0, 0}, {1, 0, 0}, {0, 1, 0}, {0.1, 0.1, 0}, {1.1, 0.1, 0}, {0.1, 1.1, 0}};
  const std::vector<std::array<int, 3>> t = {{0, 1, 2}, {3, 4, 5}};
  EXPECT_EQ(self_intersecting_triangles(p, t), (std::vector<int>{0, 1}));
}

}  // namespace
}  // namespace hvsa::detail
