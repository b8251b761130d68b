// Regression tests: one small named test per bug fixed so far, each naming
// the commit of the fix. Reader bugs live in io_test.cpp / io_regression_test;
// the CLI's in cli_test.cpp; the remaining library ones are collected here.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <string>
#include <stdexcept>

#include "hvsa/approximate.h"
#include "hvsa/distance.h"
#include "hvsa/errors.h"
#include "hvsa/io.h"
#include "hvsa/remesh.h"
#include "hvsa/tolerance.h"
#include "support/cad_shapes.h"
#include "support/meshes.h"
#include "support/partition_invariants.h"
#include "support/region_anchors.h"
#include "support/hausdorff.h"
#include "support/shapes.h"

namespace hvsa {
namespace {

using Eigen::Vector3d;

using test::hausdorff;

Options planar(int k) {
  Options o;
  o.proxies = k;
  o.primitives = hvsa::Primitives::only({hvsa::ProxyType::Plane});
  return o;
}

Mesh scaled(Mesh m, double s) {
  for (auto& p : m.positions) p *= s;
  return m;
}

// 8b7eea0: extreme coordinate ranges rejected clearly (they overflowed the
// moments to inf/NaN energies); the supported range still works.
TEST(Regression, ExtremeCoordinateRangesAreRejectedClearly_8b7eea0) {
  const Mesh cube = test::cube(2);
  for (const double s : {1e70, 1e-70}) {
    try {
      approximate(scaled(cube, s), planar(6));
      ADD_FAILURE() << "scale " << s << " accepted";
    } catch (const InputError& e) {
      EXPECT_NE(std::string(e.what()).find("bounding-box diagonal"), std::string::npos) << e.what();
    }
  }
  for (const double s : {1e40, 1e-40}) {
    const Options o = planar(6);
    const Mesh m = scaled(cube, s);
    const Result r = approximate(m, o);
    test::expect_partition_invariants(m, r, o);
    EXPECT_NEAR(r.energy, 0.0, 1e-9 * s * s) << s;
  }
}

// 8f3b9f6: --max-axis-spread 0 is allowed (0 was refused although the
// documented range is [0, 1]).
TEST(Regression, MaxAxisSpreadZeroIsAllowed_8f3b9f6) {
  const Mesh m = test::cylinder_strip(1.0, 3.0, 2.0, 30, 10);
  Options o;
  o.proxies = 2;
  o.fit.max_axis_spread = 0;
  EXPECT_NO_THROW(approximate(m, o));
  o.fit.max_axis_spread = 1;
  EXPECT_NO_THROW(approximate(m, o));
}

// 8f3b9f6: batched teleports count every move as tried and against the
// teleport budget (a batch of m moves counted as one try, and the budget
// was overrun).
TEST(Regression, BatchedTeleportsCountEveryMoveAsTried_8f3b9f6) {
  const Mesh m = test::find_mesh("fandisk.off").empty() ? Mesh{} : read_mesh(test::find_mesh("fandisk.off"));
  ASSERT_GT(m.num_faces(), 0u) << "fandisk.off not found in " << test::mesh_search_path();
  for (const int budget : {6, 20}) {
    Options o = planar(120);
    o.teleport_batch = 8;  // 120 / 8 = 15 moves in the first batch
    o.max_teleports = budget;
    const Result r = approximate(m, o);
    EXPECT_LE(r.teleports, r.teleports_tried);
    EXPECT_LE(r.teleports_tried, budget) << "more moves tried than the budget";
    EXPECT_GT(r.teleports_tried, 0);
    // teleport(count) reports every move it made as tried.
    HybridVsa vsa(m, o);
    vsa.initialize_seeds();
    vsa.run_to_convergence(o.planar.max_iterations);
    const int kept = vsa.teleport(8);
    const Result after = vsa.result();
    EXPECT_EQ(after.teleports, kept);
    EXPECT_GE(after.teleports_tried, kept);
    EXPECT_LE(after.teleports_tried, 8);
  }
}

// 8f7c771: a QEM optimum farther than the edge's length falls back to the
// best of its ends and midpoint. On a flat grid every interior quadric is
// singular along the plane, and "optima" anywhere on it tore the mesh:
// vertices must stay on the plane and inside the grid.
TEST(Regression, SingularQuadricsKeepVerticesWithinTheSurface_8f7c771) {
  const Mesh grid = test::plane_grid(20, Vector3d(0, 0, 0), Vector3d(1, 0, 0), Vector3d(0, 1, 0));
  for (const std::size_t target : {200u, 50u, 10u}) {
    const Mesh q = simplify_qem(grid, target);
    EXPECT_LE(q.num_faces(), target + 2);
    for (const auto& t : q.triangles)
      for (int v : t) {
        const Vector3d& p = q.positions[v];
        EXPECT_NEAR(p.z(), 0.0, 1e-12);
        EXPECT_TRUE(p.x() >= -1e-12 && p.x() <= 1 + 1e-12 && p.y() >= -1e-12 && p.y() <= 1 + 1e-12)
            << p.transpose();
      }
    // The square's corners are kept: the coarse grid covers the square.
    EXPECT_LT(hausdorff(grid, q), 1e-9) << target;
  }
}

// f3a631d: with on-proxy placement, a vertex on the boundary of two nearly
// tangent planes was put on their intersection line, far away. A sheet folded
// by 0.5 degrees along x = 0.5, one region (and plane proxy) per half.
TEST(Regression, NearlyTangentProxiesKeepBoundaryVerticesNear_f3a631d) {
  const double angle = 0.5 * M_PI / 180;
  Mesh m = test::plane_grid(24, Vector3d(0, 0, 0), Vector3d(1, 0, 0), Vector3d(0, 1, 0));
  for (auto& p : m.positions)
    if (p.x() > 0.5) p.z() = (p.x() - 0.5) * std::tan(angle);
  Options o = planar(2);
  const Result r = approximate(m, o);
  test::expect_partition_invariants(m, r, o);
  RemeshOptions ro;
  ro.target_faces = 60;
  ro.placement = RemeshPlacement::OnProxies;
  const RemeshResult rm = remesh(m, r, ro);
  for (const auto& p : rm.mesh.positions) ASSERT_TRUE(p.allFinite());
  // The fold's height is 0.5 tan(0.5°) = 0.0044: a vertex sent off along the
  // nearly parallel intersection would be metres away.
  EXPECT_LT(hausdorff(m, rm.mesh), 0.01);
}

// b77c857: without a target (target_faces 0) the structure rules decide
// where to stop and are never dropped; structure_relaxed only when collapses
// followed the relaxation.
TEST(Regression, WithoutATargetTheStructureRulesHold_b77c857) {
  const auto shape = test::rounded_box(1.0, 0.8, 0.6, 0.15, 14);
  Options o;
  o.proxies = shape.num_patches();
  const Result r = approximate(shape.mesh, o);
  RemeshOptions ro;
  ro.target_faces = 0;
  ro.fit_rounds = 0;  // the fit may move anchors along the surface
  const RemeshResult rm = remesh(shape.mesh, r, ro);
  EXPECT_FALSE(rm.structure_relaxed);
  EXPECT_GT(rm.collapses, 0u);
  EXPECT_LT(rm.mesh.num_faces(), shape.mesh.num_faces());
  // Every anchor (a vertex of three or more regions) is still a vertex.
  for (const Vector3d& a : test::anchors_of(shape.mesh, r.labels)) {
    bool found = false;
    for (const auto& p : rm.mesh.positions) found = found || (p - a).norm() < 1e-12;
    EXPECT_TRUE(found) << a.transpose();
  }
  // A target the input already meets: nothing collapsed, nothing relaxed.
  ro.target_faces = shape.mesh.num_faces();
  const RemeshResult same = remesh(shape.mesh, r, ro);
  EXPECT_EQ(same.collapses, 0u);
  EXPECT_FALSE(same.structure_relaxed);
  EXPECT_TRUE(same.target_reached);
}

// c906efe: Lloyd iteration with patience keeps the best partition seen (a
// greedy step that raised the energy was kept before). Checked step by step
// in partition_test (StepEnergyMatchesItsPartitionAndConvergenceKeepsTheLowest);
// here the end-to-end consequence: approximate() never ends above the
// energy right after seeding.
TEST(Regression, ConvergenceNeverEndsAboveTheSeeding_c906efe) {
  const Mesh m = test::find_mesh("fandisk.off").empty() ? Mesh{} : read_mesh(test::find_mesh("fandisk.off"));
  ASSERT_GT(m.num_faces(), 0u);
  for (const Seeding seeding : {Seeding::Hierarchical, Seeding::Farthest, Seeding::Random}) {
    Options o = planar(40);
    o.seeding = seeding;
    o.max_teleports = 0;
    HybridVsa vsa(m, o);
    vsa.initialize_seeds();
    const double seeded = vsa.energy();
    vsa.run_to_convergence(o.planar.max_iterations);
    EXPECT_LE(vsa.energy(), seeded) << int(seeding);
  }
}

// a74c5df: quadrics in absolute coordinates lost their digits 1e5 and more
// from the origin (a unit sphere's QEM error went from 2 % to 16-19 %).
// (Moved here from remesh_test.cpp.)
TEST(Regression, SimplifyQemFarFromTheOriginAsGoodAsAtIt_a74c5df) {
  const auto shape = test::capped_cylinder(0.5, 1.0, 20);
  const double near = hausdorff(shape.mesh, simplify_qem(shape.mesh, 200));
  for (double offset : {1e5, 1e9}) {
    const Mesh far = test::translated(shape.mesh, Eigen::Vector3d(offset, -offset, offset));
    const Mesh q = simplify_qem(far, 200);
    EXPECT_LE(q.num_faces(), 200u);
    EXPECT_LT(hausdorff(far, q), 1.5 * near + 1e-9) << offset;
  }
}

// a74c5df, as above, for the structure-preserving remesh.
TEST(Regression, RemeshFarFromTheOriginAsGoodAsAtIt_a74c5df) {
  const auto shape = test::rounded_box(1.0, 0.8, 0.6, 0.15, 14);
  Options o;
  o.proxies = shape.num_patches();
  RemeshOptions ro;
  ro.target_faces = 400;
  const Result r = approximate(shape.mesh, o);
  const double near = hausdorff(shape.mesh, remesh(shape.mesh, r, ro).mesh);
  const Mesh far = test::translated(shape.mesh, Eigen::Vector3d(1e9, 1e9, -1e9));
  const Result rf = approximate(far, o);
  const RemeshResult rm = remesh(far, rf, ro);
  EXPECT_TRUE(rm.target_reached);
  EXPECT_LT(hausdorff(far, rm.mesh), 1.5 * near + 1e-9);
}

// a74c5df: the triangle count came from the collapsed edges' own faces, so a
// mesh that was already small enough was still decimated (CGAL removes
// degenerate edges first) and target_reached could be wrong either way.
// (Moved here from remesh_test.cpp.)
TEST(Regression, AMeshAtOrBelowTheTargetIsLeftAlone_a74c5df) {
  const Mesh cube = test::cube(2);
  Options o;
  o.proxies = 6;
  const Result r = approximate(cube, o);
  RemeshOptions ro;
  ro.target_faces = 48;
  const RemeshResult rm = remesh(cube, r, ro);
  EXPECT_EQ(rm.mesh.num_faces(), 48u);
  EXPECT_EQ(rm.collapses, 0u);
  EXPECT_TRUE(rm.target_reached);
  EXPECT_EQ(simplify_qem(cube, 100).num_faces(), 48u);
}

// 8b7eea0: input polygons are labelled whole and k counts input faces (k was
// checked against triangles and a quad could be split between regions). The
// full check is partition_test's PolygonsStayWholeAndCountAsOneFace; here the
// count: k may not exceed the number of input polygons.
TEST(Regression, KCountsInputPolygons_8b7eea0) {
  Mesh m = test::cube(1);  // 6 quads, 12 triangles
  m.source_face.resize(m.num_faces());
  for (std::size_t t = 0; t < m.num_faces(); ++t) m.source_face[t] = int(t / 2);
  m.input_face_count = 6;
  EXPECT_THROW(approximate(m, planar(7)), InputError);
  const Options o = planar(6);
  const Result r = approximate(m, o);
  test::expect_partition_invariants(m, r, o);
}

// The stepwise engine read an empty label vector when a step came before
// initialize_seeds(); now every step checks its precondition.
TEST(Regression, HybridVsaStepsNeedTheSeedsFirst) {
  const Mesh cube = test::cube(2);
  HybridVsa vsa(cube, planar(6));
  EXPECT_THROW(vsa.step(), std::logic_error);
  EXPECT_THROW(vsa.run_to_convergence(5), std::logic_error);
  EXPECT_THROW(vsa.teleport(), std::logic_error);
  EXPECT_THROW(vsa.set_phase(1), std::logic_error);
  EXPECT_THROW(vsa.result(), std::logic_error);
  vsa.initialize_seeds();
  EXPECT_THROW(vsa.initialize_seeds(), std::logic_error);
  EXPECT_NO_THROW(vsa.step());
  EXPECT_EQ(vsa.result().regions.size(), 6u);
}

// Library errors name the option's field, never a command-line flag.
// The fast measurement met T at k = 10 and the full one missed (1.006 %
// against 1 %): the search grew to 11, merged back to 10 and confirmed it
// again, forever. Every confirm is now of a k above the last rejected one;
// a repeat stops the search here instead of hanging the test.
TEST(Regression, ARejectedPickIsNeverConfirmedAgain_776caa4) {
  const std::string path = std::string(HVSA_CGAL_MESHES) + "/rotor_small.off";
  if (!std::filesystem::exists(path)) GTEST_SKIP() << path << " not found (libcgal-demo)";
  const Mesh mesh = read_mesh(path);
  ToleranceOptions t;
  t.tolerance = 0.01;
  int rejected = -1, confirms = 0;
  t.progress = [&](const SearchStep& s) {
    if (s.action != "confirm") return;
    ++confirms;
    if (s.proxies <= rejected)
      throw std::runtime_error("confirmed k " + std::to_string(s.proxies) + " after k " + std::to_string(rejected) +
                               " was rejected");
    if (!s.met) rejected = s.proxies;
  };
  const ToleranceResult r = approximate_to_tolerance(mesh, Options{}, t);
  EXPECT_TRUE(r.met);
  EXPECT_LE(r.error, 0.01);
  EXPECT_GE(confirms, 1);
}

TEST(Regression, OptionErrorsNameTheFieldNotAFlag) {
  auto message = [](const Options& o) {
    try {
      validate(o);
    } catch (const UsageError& e) {
      return std::string(e.what());
    }
    return std::string();
  };
  Options o;
  o.hybrid.max_iterations = 0;
  EXPECT_EQ(message(o), "hybrid.max_iterations must be at least 1 (got 0)");
  o = Options{};
  o.planar.tolerance = -1;
  EXPECT_EQ(message(o), "planar.tolerance must be a finite number >= 0");
  o = Options{};
  o.max_teleports = -1;
  EXPECT_EQ(message(o), "max_teleports must be >= 0");
  EXPECT_EQ(message(Options{}), "");
  // k below the number of components: the message gives the bound in words.
  Mesh two = test::cube(1);
  const std::size_t nv = two.positions.size();
  Mesh other = test::cube(1);
  for (auto& p : other.positions) two.positions.push_back(p + Eigen::Vector3d(5, 0, 0));
  for (auto t : other.triangles) two.triangles.push_back({t[0] + int(nv), t[1] + int(nv), t[2] + int(nv)});
  try {
    approximate(two, planar(1));
    ADD_FAILURE() << "k = 1 on two components was accepted";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("k must be at least 2"), std::string::npos) << e.what();
    EXPECT_EQ(std::string(e.what()).find("-k"), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace hvsa
