// Two-stage edge collapse (approximation/block_collapse.h): blocks
// decimated side by side, then the whole, against one collapse of the whole.
#include <gtest/gtest.h>

#include <algorithm>

#include <tbb/global_control.h>

#include "approximation/block_collapse.h"
#include "hvsa/distance.h"
#include "support/cad_shapes.h"
#include "support/shapes.h"

namespace {

using hvsa::Mesh;
using hvsa::test::edges_not_shared_by_two;
using hvsa::detail::CollapseOptions;
using hvsa::detail::CollapseResult;

Mesh as_mesh(const CollapseResult& c) {
  Mesh m;
  m.positions = c.positions;
  m.triangles = c.triangles;
  return m;
}


hvsa::DistanceReport distance(const Mesh& a, const Mesh& b) {
  hvsa::DistanceOptions o;
  o.samples = 50000;
  return hvsa::measure_distance(a, b, o);
}

TEST(BlockCollapse, APlainDecimationIsAsCloseAsOneOfTheWholeMesh) {
  const auto shape = hvsa::test::rounded_box(1.0, 0.8, 0.6, 0.15, 60);
  const Mesh mesh = hvsa::test::with_noise(shape.mesh, 1e-3, 3);
  CollapseOptions o;
  o.target_faces = 2000;
  const CollapseResult whole = hvsa::detail::collapse_edges(mesh, o);
  const CollapseResult blocks =
      hvsa::detail::collapse_edges_in_blocks(mesh, o, hvsa::detail::spatial_blocks(mesh, 3), 8, 4000);
  const auto dw = distance(mesh, as_mesh(whole)), db = distance(mesh, as_mesh(blocks));
  EXPECT_EQ(blocks.triangles.size(), whole.triangles.size());
  EXPECT_EQ(edges_not_shared_by_two(as_mesh(blocks)), 0);
  EXPECT_LE(db.hausdorff, 1.25 * dw.hausdorff);
  EXPECT_LE(db.rms, 1.15 * dw.rms);
}

TEST(BlockCollapse, RegionsAsBlocksKeepTheStructureAndTheError) {
  // A rounded box, each face, edge fillet and corner ball a region: the
  // regions are the blocks, their boundaries locked in the first stage.
  const auto shape = hvsa::test::rounded_box(1.0, 0.8, 0.6, 0.15, 60);
  CollapseOptions o;
  o.target_faces = 600;
  o.regions = shape.patch;
  const CollapseResult whole = hvsa::detail::collapse_edges(shape.mesh, o);
  const int regions = 1 + *std::max_element(shape.patch.begin(), shape.patch.end());
  const CollapseResult blocks = hvsa::detail::collapse_edges_in_blocks(
      shape.mesh, o, shape.patch, regions, hvsa::detail::first_stage_faces(shape.mesh.num_faces(), 600, 16));
  EXPECT_EQ(blocks.triangles.size(), whole.triangles.size());
  EXPECT_EQ(blocks.anchors, whole.anchors);
  EXPECT_FALSE(blocks.structure_relaxed);
  EXPECT_EQ(edges_not_shared_by_two(as_mesh(blocks)), 0);
  // Every region is still there.
  std::vector<char> seen(regions, 0);
  for (int r : blocks.regions) seen[r] = 1;
  EXPECT_EQ(std::count(seen.begin(), seen.end(), 1), regions);
  const auto dw = distance(shape.mesh, as_mesh(whole)), db = distance(shape.mesh, as_mesh(blocks));
  EXPECT_LE(db.hausdorff, 1.25 * dw.hausdorff);
  EXPECT_LE(db.rms, 1.1 * dw.rms);
}

TEST(BlockCollapse, TheThreadCountChangesNothing) {
  const auto shape = hvsa::test::rounded_box(1.0, 0.8, 0.6, 0.15, 40);
  const Mesh mesh = hvsa::test::with_noise(shape.mesh, 1e-3, 5);
  CollapseOptions o;
  o.target_faces = 800;
  const std::vector<int> blocks = hvsa::detail::spatial_blocks(mesh, 3);
  const CollapseResult many = hvsa::detail::collapse_edges_in_blocks(mesh, o, blocks, 8, 2000);
  CollapseResult one;
  {
    tbb::global_control single(tbb::global_control::max_allowed_parallelism, 1);
    one = hvsa::detail::collapse_edges_in_blocks(mesh, o, blocks, 8, 2000);
  }
  EXPECT_EQ(many.triangles, one.triangles);
  EXPECT_EQ(many.positions, one.positions);
}

TEST(BlockCollapse, SpatialBlocksAreEqualInSize) {
  const Mesh mesh = hvsa::test::cube(20);  // 4800 triangles
  const std::vector<int> block = hvsa::detail::spatial_blocks(mesh, 3);
  std::vector<int> count(8, 0);
  for (int b : block) ++count[b];
  for (int c : count) EXPECT_EQ(c, 600);
}

}  // namespace
