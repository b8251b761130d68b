// Multi-resolution (Options::multiresolution): the coarse copy by vertex
// clustering keeps the surface and its parts, and a partition converged on
// the copy and refined on the mesh recovers the structure as well as a run on
// the mesh itself.
#include <gtest/gtest.h>

#include <cmath>
#include <optional>

#include <tbb/global_control.h>

#include "hvsa/approximate.h"
#include "mesh/face_adjacency.h"
#include "mesh/vertex_clustering.h"
#include "support/cad_shapes.h"
#include "support/partition_invariants.h"
#include "support/shapes.h"

namespace {

using hvsa::Mesh;

std::vector<int> components_of(const Mesh& m) {
  std::vector<int> c;
  hvsa::detail::label_components(hvsa::detail::build_face_adjacency(m.triangles), c);
  return c;
}

// Distance of a point to the surface of the cube [0, 1]³ (test::cube).
double to_cube_surface(const Eigen::Vector3d& p) {
  const Eigen::Vector3d q = (p - Eigen::Vector3d::Constant(0.5)).cwiseAbs();
  const Eigen::Vector3d outside = (q - Eigen::Vector3d::Constant(0.5)).cwiseMax(0.0);
  const double inside = std::min(0.0, (q - Eigen::Vector3d::Constant(0.5)).maxCoeff());
  return outside.norm() + std::abs(inside);
}

TEST(VertexClustering, QuadricVerticesOfACubeLieOnItsFacesEdgesAndCorners) {
  // The quadric puts a cell's vertex on the cube's face plane, on its edge
  // line or at its corner; the cell means alone would cut the corners by
  // about half a cell.
  const Mesh fine = hvsa::test::cube(60);  // 43200 triangles
  const auto c = hvsa::detail::cluster_vertices(fine, components_of(fine), 2000);
  ASSERT_GT(c.mesh.num_faces(), 1000u);
  EXPECT_LT(c.mesh.num_faces(), 4000u);
  double worst = 0;
  for (const auto& p : c.mesh.positions) worst = std::max(worst, to_cube_surface(p));
  EXPECT_LT(worst, 1e-9);
  // All eight corners are vertices of the copy.
  for (int corner = 0; corner < 8; ++corner) {
    const Eigen::Vector3d at(corner & 1, (corner >> 1) & 1, (corner >> 2) & 1);
    double nearest = 1;
    for (const auto& p : c.mesh.positions) nearest = std::min(nearest, (p - at).norm());
    EXPECT_LT(nearest, 1e-9) << "corner " << corner;
  }
  ASSERT_EQ(c.source_face.size(), c.mesh.num_faces());
}

TEST(VertexClustering, PartsCloserThanACellStaySeparate) {
  // Two cubes 1/100 apart, cells about 1/20 wide: clustering over both
  // would weld them into one part.
  const Mesh a = hvsa::test::cube(40);
  const Mesh both = hvsa::test::concatenate(a, hvsa::test::translated(a, {1.01, 0, 0}));
  const auto c = hvsa::detail::cluster_vertices(both, components_of(both), 2000);
  EXPECT_EQ(hvsa::count_components(c.mesh), 2);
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
  // The clustering, the edge collapse, the coarse run and the fine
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
