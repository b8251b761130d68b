// Multi-resolution (Options::multiresolution): the coarse copy keeps the
// surface, its topology and its parts, and a partition converged on
// the copy and refined on the mesh recovers the structure as well as a run on
// the mesh itself.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <map>
#include <optional>

#include <tbb/global_control.h>

#include "hvsa/approximate.h"
#include "vsa/multiresolution.h"
#include "support/cad_shapes.h"
#include "support/partition_invariants.h"
#include "support/shapes.h"

namespace {

using hvsa::Mesh;
using hvsa::test::edges_not_shared_by_two;


TEST(CoarseCopy, AThinPlateStaysAClosedManifold) {
  // A plate 1/300 thick: cells of a uniform grid about 1/30 wide hold both
  // sheets, and vertex clustering welded them (non-manifold edges, faces of
  // no area); the flooding then crossed from one side to the other.
  Mesh plate = hvsa::test::cube(60);  // 43200 triangles
  for (auto& p : plate.positions) p.z() *= 0.003;
  ASSERT_EQ(edges_not_shared_by_two(plate), 0);
  const Mesh c = hvsa::detail::coarse_copy(plate, 2000, {});
  EXPECT_LE(c.num_faces(), 2000u);
  EXPECT_GT(c.num_faces(), 1000u);
  EXPECT_EQ(edges_not_shared_by_two(c), 0);
  EXPECT_EQ(hvsa::count_components(c), 1);
}

TEST(CoarseCopy, ANoisyClosedPartStaysAClosedManifoldWithoutDegenerateFaces) {
  // Vertex noise of 0.3 times the edge length folds triangles inside a
  // cell; a copy by clustering kept the folds and slivers of no area.
  const auto shape = hvsa::test::rounded_box(1.0, 0.8, 0.6, 0.15, 60);
  double edge = 0;
  for (const auto& t : shape.mesh.triangles) edge += (shape.mesh.positions[t[1]] - shape.mesh.positions[t[0]]).norm();
  edge /= double(shape.mesh.num_faces());
  const Mesh noisy = hvsa::test::with_noise(shape.mesh, 0.3 * edge, 7);
  ASSERT_EQ(edges_not_shared_by_two(noisy), 0);
  const Mesh c = hvsa::detail::coarse_copy(noisy, 4000, {});
  EXPECT_LE(c.num_faces(), 4000u);
  EXPECT_EQ(edges_not_shared_by_two(c), 0);
  int degenerate = 0;
  for (const auto& t : c.triangles)
    degenerate += (c.positions[t[1]] - c.positions[t[0]]).cross(c.positions[t[2]] - c.positions[t[0]]).norm() < 1e-12;
  EXPECT_EQ(degenerate, 0);
}

TEST(CoarseCopy, ReportsItsProgress) {
  const Mesh m = hvsa::test::cube(40);
  double last = -1;
  int calls = 0;
  hvsa::detail::coarse_copy(m, 2000, [&](const hvsa::Progress& p) {
    EXPECT_EQ(p.phase, "coarse copy");
    EXPECT_GE(p.fraction, last);
    last = p.fraction;
    ++calls;
  });
  EXPECT_GT(calls, 0);
  EXPECT_LE(last, 1.0);
}

TEST(CoarseCopy, PartsCloserThanTheCopysEdgesStaySeparate) {
  // Two cubes 1/100 apart, the copy's edges about 1/20 long.
  const Mesh a = hvsa::test::cube(40);
  const Mesh both = hvsa::test::concatenate(a, hvsa::test::translated(a, {1.01, 0, 0}));
  EXPECT_EQ(hvsa::count_components(hvsa::detail::coarse_copy(both, 2000, {})), 2);
}

double type_accuracy(const hvsa::test::LabelledMesh& shape, const hvsa::Result& r) {
  double right = 0, all = 0;
  for (std::size_t f = 0; f < shape.mesh.num_faces(); ++f) {
    const auto& t = shape.mesh.triangles[f];
    const auto& P = shape.mesh.positions;
    const double a = 0.5 * (P[t[1]] - P[t[0]]).cross(P[t[2]] - P[t[0]]).norm();
    all += a;
    if (hvsa::type_of(r.regions[r.labels[f]].proxy) == shape.patch_type[shape.patch[f]]) right += a;
  }
  return right / all;
}

TEST(Multiresolution, RoundedBoxFromACoarseCopyMatchesTheDirectRun) {
  const auto shape = hvsa::test::rounded_box(1.0, 0.8, 0.6, 0.15, 60);
  ASSERT_GT(shape.mesh.num_faces(), 20000u);
  hvsa::Options o;
  o.proxies = shape.num_patches();
  o.multiresolution.enabled = false;
  const hvsa::Result direct = hvsa::approximate(shape.mesh, o);
  EXPECT_EQ(direct.coarse_faces, 0u);
  o.multiresolution.enabled = true;
  o.multiresolution.min_faces = 10000;
  o.multiresolution.coarse_faces = 8000;
  const hvsa::Result multi = hvsa::approximate(shape.mesh, o);
  ASSERT_GT(multi.coarse_faces, 4000u);
  EXPECT_LT(multi.coarse_faces, 16000u);
  hvsa::test::expect_partition_invariants(shape.mesh, multi, o);
  ASSERT_FALSE(multi.phases.empty());
  EXPECT_EQ(multi.phases.back().name, "fine");
  // The types by area at least as right as the direct run's (less 2 points),
  // and the energy on the mesh within 25 % of it.
  const double direct_types = type_accuracy(shape, direct), multi_types = type_accuracy(shape, multi);
  EXPECT_GT(direct_types, 0.9);
  EXPECT_GE(multi_types, direct_types - 0.02) << "direct " << direct_types;
  EXPECT_LE(multi.energy, 1.25 * direct.energy) << "direct " << direct.energy;
}

TEST(Multiresolution, TheSameResultAtAnyThreadCount) {
  // The copy beside the setup, the coarse run and the fine
  // refinement each run parallel loops; none may depend on the scheduling.
  const auto shape = hvsa::test::rounded_box(1.0, 0.8, 0.6, 0.15, 60);
  hvsa::Options o;
  o.proxies = shape.num_patches();
  o.multiresolution.enabled = true;
  o.multiresolution.min_faces = 10000;
  o.multiresolution.coarse_faces = 8000;
  std::optional<hvsa::Result> first;
  for (int threads : {1, 2, 3}) {
    const tbb::global_control limit(tbb::global_control::max_allowed_parallelism, threads);
    hvsa::Result r = hvsa::approximate(shape.mesh, o);
    ASSERT_GT(r.coarse_faces, 0u);
    if (!first) {
      first = std::move(r);
      continue;
    }
    EXPECT_EQ(r.labels, first->labels) << threads << " threads";
    EXPECT_EQ(r.energy, first->energy) << threads << " threads";
    EXPECT_EQ(r.coarse_faces, first->coarse_faces) << threads << " threads";
  }
}

TEST(Multiresolution, SmallMeshesArePartitionedDirectly) {
  const Mesh m = hvsa::test::cube(10);
  hvsa::Options o;
  o.proxies = 6;
  o.multiresolution.enabled = true;
  EXPECT_EQ(hvsa::approximate(m, o).coarse_faces, 0u);
}

}  // namespace
