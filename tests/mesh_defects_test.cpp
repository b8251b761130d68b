// hvsa::mesh_defects counts what the reader keeps but a user should hear of.
#include <gtest/gtest.h>

#include "hvsa/mesh.h"
#include "support/shapes.h"

namespace hvsa {
namespace {

TEST(MeshDefects, AClosedManifoldMeshHasNone) {
  const Mesh ball = test::sphere_cap(Eigen::Vector3d::Zero(), 1.0, M_PI / 2, 6, 12);  // open: a border
  const MeshDefects d = mesh_defects(ball);
  EXPECT_FALSE(d.any());
  EXPECT_EQ(d.border_edges, 12u);  // the cap's rim
  Mesh tetra;
  tetra.positions = {{0, 0, 0}, {1, 0, 0}, {0, 1, 0}, {0, 0, 1}};
  tetra.triangles = {{0, 2, 1}, {0, 1, 3}, {1, 2, 3}, {0, 3, 2}};
  const MeshDefects t = mesh_defects(tetra);
  EXPECT_FALSE(t.any());
  EXPECT_EQ(t.border_edges, 0u);
}

TEST(MeshDefects, EachKindIsCountedOnce) {
  Mesh m;
  m.positions = {{0, 0, 0}, {1, 0, 0}, {0, 1, 0}, {0, 0, 1}, {0, -1, 0}, {2, 0, 0}, {0, 0, -1}};
  m.triangles = {
      {0, 1, 2},  // the fan of edge 0-1: three triangles, a non-manifold edge
      {0, 1, 3}, {1, 0, 4},
      {2, 1, 0},  // {0, 1, 2} again, the other way round: a duplicate (and edges 1-2, 0-2 shared twice)
      {0, 0, 5},  // a repeated vertex
      {0, 1, 5},  // on the line y = z = 0: no area (and a fourth triangle on 0-1)
  };
  const MeshDefects d = mesh_defects(m);
  EXPECT_EQ(d.repeated_vertex_triangles, 1u);
  EXPECT_EQ(d.zero_area_triangles, 1u);
  EXPECT_EQ(d.duplicate_triangles, 1u);
  EXPECT_EQ(d.non_manifold_edges, 1u);  // 0-1 (5 triangles); 1-2 and 0-2 have two each
  // Borders: 0-3, 1-3, 0-4, 1-4, 0-5, 1-5; not the repeated-vertex triangle's.
  EXPECT_EQ(d.border_edges, 6u);
  EXPECT_TRUE(d.any());
}

}  // namespace
}  // namespace hvsa
