// approximate_to_tolerance: the pick meets the tolerance by the full
// measurement it reports, the log is consistent, the cap is honoured, and
// the result does not depend on the thread count.
#include <gtest/gtest.h>
#include <tbb/global_control.h>

#include "hvsa/distance.h"
#include "hvsa/errors.h"
#include "hvsa/projection.h"
#include "hvsa/tolerance.h"
#include "support/partition_invariants.h"
#include "support/shapes.h"

using namespace hvsa;
using Eigen::Vector3d;

namespace {

Options planar() {
  Options o;
  o.primitives = Primitives::only({ProxyType::Plane});
  return o;
}

// A cylinder strip welded to a plate along a line: a plane and a cylinder
// at a coarse tolerance, more planes at a fine one.
Mesh plate_and_cylinder() {
  return test::concatenate(test::cylinder_strip(1.0, 1.5, 2.0, 24, 8),
                           test::plane_grid(8, Vector3d(1, 0, 0), Vector3d(1.5, 0, 0), Vector3d(0, 0, 2)));
}

}  // namespace

TEST(Tolerance, CubeNeedsSixPlanes) {
  const Mesh mesh = test::cube(3);
  ToleranceOptions t;
  t.tolerance = 1e-6;
  const ToleranceResult r = approximate_to_tolerance(mesh, planar(), t);
  EXPECT_TRUE(r.met);
  ASSERT_EQ(r.result.regions.size(), 6u);
  Options o = planar();
  o.proxies = 6;
  test::expect_partition_invariants(mesh, r.result, o);
  // The error is the full measurement of the projection, recomputed here.
  const DistanceReport d = measure_distance(mesh, project_vertices(mesh, r.result), t.distance);
  EXPECT_EQ(r.error, d.hausdorff / d.diagonal);
  ASSERT_FALSE(r.log.empty());
  EXPECT_EQ(r.log.back().action, "confirm");
  EXPECT_TRUE(r.log.back().full);
  EXPECT_EQ(r.log.back().proxies, 6);
}

TEST(Tolerance, AVertexNoTriangleUsesDoesNotSizeTheSurface) {
  // The tester's cube with one unused vertex at (1e6, 1e6, 1e6): the
  // diagonal was 1.73e6, so 1 % of it accepted one sphere for the whole
  // cube. The diagonal is the triangles' box, and the search needs 6 planes.
  Mesh mesh = test::cube(3);
  const double diagonal = bounding_box_diagonal(mesh);
  mesh.positions.emplace_back(1e6, 1e6, 1e6);
  EXPECT_EQ(bounding_box_diagonal(mesh), diagonal);
  EXPECT_NEAR(diagonal, std::sqrt(3.0), 1e-12);
  ToleranceOptions t;
  t.tolerance = 0.01;
  const ToleranceResult r = approximate_to_tolerance(mesh, Options{}, t);
  EXPECT_TRUE(r.met);
  EXPECT_LE(r.error, 0.01);
  EXPECT_EQ(r.distance.diagonal, diagonal);
  ASSERT_EQ(r.result.regions.size(), 6u);
  for (const Region& g : r.result.regions) EXPECT_EQ(type_of(g.proxy), ProxyType::Plane);
}

TEST(Tolerance, FinerToleranceNeverFewerProxiesAndEveryPickMeetsIt) {
  const Mesh mesh = plate_and_cylinder();
  std::size_t previous = 0;
  for (double tol : {0.02, 0.005, 0.001}) {
    for (ToleranceMeasure m : {ToleranceMeasure::Hausdorff, ToleranceMeasure::Rms}) {
      ToleranceOptions t;
      t.tolerance = tol;
      t.measure = m;
      t.distance.samples = 50000;  // still more than the search's fast 20,000; a quarter of the default's time
      const ToleranceResult r = approximate_to_tolerance(mesh, Options{}, t);
      EXPECT_TRUE(r.met) << tol;
      EXPECT_LE(r.error, tol);
      const DistanceReport d = measure_distance(mesh, project_vertices(mesh, r.result), t.distance);
      EXPECT_EQ(r.error, (m == ToleranceMeasure::Hausdorff ? d.hausdorff : d.rms) / d.diagonal);
      if (m == ToleranceMeasure::Hausdorff) {
        EXPECT_GE(r.result.regions.size() + 1, previous) << "tolerance " << tol;  // one of slack: greedy
        previous = r.result.regions.size();
      }
    }
  }
}

TEST(Tolerance, CapReachedReturnsTheBestFound) {
  const Mesh mesh = test::cube(3);
  ToleranceOptions t;
  t.tolerance = 1e-6;
  t.max_proxies = 4;
  const ToleranceResult r = approximate_to_tolerance(mesh, planar(), t);
  EXPECT_FALSE(r.met);
  EXPECT_LE(r.result.regions.size(), 4u);
  EXPECT_GT(r.error, 1e-6);
  for (const SearchStep& s : r.log) EXPECT_LE(s.proxies, 4);
}

TEST(Tolerance, SameResultAtAnyThreadCount) {
  const Mesh mesh = plate_and_cylinder();
  ToleranceOptions t;
  t.tolerance = 0.002;
  std::vector<int> first;
  for (int threads : {1, 2, 4}) {
    tbb::global_control limit(tbb::global_control::max_allowed_parallelism, threads);
    const ToleranceResult r = approximate_to_tolerance(mesh, Options{}, t);
    if (first.empty()) first = r.result.labels;
    else EXPECT_EQ(r.result.labels, first) << threads << " threads";
  }
}

TEST(Tolerance, BadOptionsThrow) {
  const Mesh mesh = test::cube(1);
  ToleranceOptions t;
  t.tolerance = 0;
  EXPECT_THROW(approximate_to_tolerance(mesh, Options{}, t), UsageError);
  t.tolerance = 0.01;
  t.max_proxies = 0;
  EXPECT_THROW(approximate_to_tolerance(mesh, Options{}, t), UsageError);
}

TEST(Tolerance, ParameterCounts) {
  EXPECT_EQ(parameter_count(Plane{}), 3);
  EXPECT_EQ(parameter_count(Cylinder{}), 5);
  Blend b;
  b.control.resize(5);
  EXPECT_EQ(parameter_count(b), 16);
}
