// Vertex projection, structure-weighted remeshing and plain QEM (paper §4).
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <map>
#include <set>

#include "hvsa/approximate.h"
#include "hvsa/distance.h"
#include "hvsa/errors.h"
#include "hvsa/projection.h"
#include "hvsa/remesh.h"
#include "support/cad_shapes.h"
#include "support/region_anchors.h"
#include "support/hausdorff.h"
#include "support/shapes.h"

namespace hvsa {
namespace {

using Eigen::Vector3d;

/// A Result with every face in one region whose proxy is `proxy`.
Result single_region(const Mesh& m, Proxy proxy) {
  Result r;
  r.labels.assign(m.num_faces(), 0);
  Region region;
  region.proxy = std::move(proxy);
  for (std::size_t f = 0; f < m.num_faces(); ++f) region.faces.push_back(int(f));
  r.regions.push_back(region);
  return r;
}

/// Every undirected edge in exactly two triangles, each directed edge in one
/// (closed, manifold, consistently oriented), no triangle with a repeated
/// vertex, Euler characteristic `euler`.
void expect_closed_manifold(const Mesh& m, int euler) {
  std::map<std::pair<int, int>, int> directed;
  for (const auto& t : m.triangles) {
    ASSERT_TRUE(t[0] != t[1] && t[1] != t[2] && t[0] != t[2]);
    for (int i = 0; i < 3; ++i) ++directed[{t[i], t[(i + 1) % 3]}];
  }
  for (const auto& [e, n] : directed) {
    EXPECT_EQ(n, 1) << "directed edge " << e.first << "->" << e.second << " used " << n << " times";
    EXPECT_EQ(directed.count({e.second, e.first}), 1u) << "border edge " << e.first << "-" << e.second;
  }
  std::set<int> used;
  for (const auto& t : m.triangles) used.insert(t.begin(), t.end());
  const long long v = static_cast<long long>(used.size()), f = static_cast<long long>(m.num_faces());
  const long long e = static_cast<long long>(directed.size()) / 2;
  EXPECT_EQ(v - e + f, euler);
}

/// Hausdorff distance from 20k samples a side (plus vertices and midpoints):
/// plenty for these sizes, and quick under the sanitizers.
using test::hausdorff;

void expect_finite(const Mesh& m) {
  for (const auto& p : m.positions) ASSERT_TRUE(p.allFinite());
}

TEST(Projection, VerticesOnTheirProxyDoNotMove) {
  const Vector3d c(0.3, -1.2, 2.0);
  const Mesh cap = test::sphere_cap(c, 0.7, 1.2, 12, 24);
  const Mesh p = project_vertices(cap, single_region(cap, Sphere{c, 0.7}));
  for (std::size_t v = 0; v < cap.num_vertices(); ++v)
    EXPECT_LT((p.positions[v] - cap.positions[v]).norm(), 1e-12) << v;

  const Mesh strip = test::cylinder_strip(0.5, 2.0, 1.5, 20, 8);
  const Mesh q = project_vertices(strip, single_region(strip, Cylinder{Vector3d::Zero(), Vector3d::UnitZ(), 0.5}));
  for (std::size_t v = 0; v < strip.num_vertices(); ++v)
    EXPECT_LT((q.positions[v] - strip.positions[v]).norm(), 1e-12) << v;
}

TEST(Projection, CubeSegmentedByItsSixPlanesIsUnchanged) {
  const Mesh cube = test::cube(6);
  Options o;
  o.proxies = 6;
  const Result r = approximate(cube, o);
  const Mesh p = project_vertices(cube, r);
  for (std::size_t v = 0; v < cube.num_vertices(); ++v)
    EXPECT_LT((p.positions[v] - cube.positions[v]).norm(), 1e-12) << v;
}

// Two triangles' partition: triangle 0 in region 0 on the plane z = 0,
// triangle 1 in region 1 on z = 1.
Result two_planes() {
  Result r;
  r.labels = {0, 1};
  r.regions.resize(2);
  r.regions[0].proxy = Plane{Vector3d::Zero(), Vector3d::UnitZ()};
  r.regions[1].proxy = Plane{Vector3d(0, 0, 1), Vector3d::UnitZ()};
  return r;
}

TEST(Projection, BoundaryVertexIsTheMeanOfItsProjections) {
  // Two triangles sharing the edge (0,1); region 0 on z = 0, region 1 on z = 1.
  Mesh m;
  m.positions = {Vector3d(0, 0, 0.25), Vector3d(1, 0, 0.25), Vector3d(0.5, 1, 0.25), Vector3d(0.5, -1, 0.25)};
  m.triangles = {{0, 1, 2}, {1, 0, 3}};
  Result r = two_planes();
  const Mesh p = project_vertices(m, r);
  EXPECT_NEAR(p.positions[0].z(), 0.5, 1e-15);  // on both: (0 + 1) / 2
  EXPECT_NEAR(p.positions[1].z(), 0.5, 1e-15);
  EXPECT_NEAR(p.positions[2].z(), 0.0, 1e-15);  // region 0 only
  EXPECT_NEAR(p.positions[3].z(), 1.0, 1e-15);  // region 1 only
  EXPECT_NEAR(p.positions[2].x(), 0.5, 1e-15);  // moved along the normal only
}

TEST(Projection, ARegionOfZeroAreaTrianglesDoesNotMoveTheSurface) {
  // A region whose triangles have no area has a proxy fitted to nothing;
  // its vertices are the surface's, so they are projected by the regions
  // with area alone. Two triangles sharing vertex 1: region 0 on z = 0,
  // region 1 the degenerate (1, 1, 2) whose proxy is the plane z = 1.
  Mesh m;
  m.positions = {Vector3d(0, 0, 0), Vector3d(1, 0, 0), Vector3d(0, 1, 0)};
  m.triangles = {{0, 1, 2}, {1, 1, 2}};
  Result r = two_planes();
  const Mesh p = project_vertices(m, r);
  for (int v = 0; v < 3; ++v) EXPECT_EQ(p.positions[v], m.positions[v]) << v;
  // A vertex of degenerate triangles alone still takes their regions.
  m.positions.emplace_back(2, 2, 0);
  m.triangles.push_back({3, 3, 3});
  r.labels.push_back(1);
  EXPECT_EQ(project_vertices(m, r).positions[3], Vector3d(2, 2, 1));
}

TEST(Projection, MismatchedLabelsAreAnError) {
  const Mesh cube = test::cube(2);
  Result r = single_region(cube, Plane{Vector3d::Zero(), Vector3d::UnitZ()});
  r.labels.pop_back();
  EXPECT_THROW(project_vertices(cube, r), InputError);
  r.labels.push_back(3);  // no region 3
  EXPECT_THROW(project_vertices(cube, r), InputError);
}

using test::anchors_of;

bool has_vertex_at(const Mesh& m, const Vector3d& p, double tol) {
  return std::any_of(m.positions.begin(), m.positions.end(),
                     [&](const Vector3d& q) { return (q - p).norm() <= tol; });
}

TEST(Remesh, CubeGoesDownToItsTwelveTrianglesKeepingTheCorners) {
  const Mesh cube = test::cube(8);
  Options o;
  o.proxies = 6;
  const Result r = approximate(cube, o);
  for (const RemeshOptions& base : {RemeshOptions{}, RemeshOptions::paper(12)}) {
    RemeshOptions ro = base;
    ro.target_faces = 12;
    const RemeshResult rm = remesh(cube, r, ro);
    EXPECT_EQ(rm.anchors, 8u);
    EXPECT_EQ(rm.mesh.num_faces(), 12u);
    EXPECT_TRUE(rm.target_reached);
    expect_closed_manifold(rm.mesh, 2);
    for (const Vector3d& a : anchors_of(cube, r.labels)) EXPECT_TRUE(has_vertex_at(rm.mesh, a, 1e-12)) << a.transpose();
    // Every coarse triangle is on one side of the cube and keeps its region.
    ASSERT_EQ(rm.face_region.size(), rm.mesh.num_faces());
    for (std::size_t f = 0; f < rm.mesh.num_faces(); ++f) {
      const auto& pl = std::get<Plane>(r.regions[rm.face_region[f]].proxy);
      for (int v : rm.mesh.triangles[f])
        EXPECT_NEAR(signed_distance(Proxy(pl), rm.mesh.positions[v]), 0.0, 1e-9);
    }
    EXPECT_LT(hausdorff(cube, rm.mesh), 1e-9);
  }
}

TEST(Remesh, BelowTheStructuresMinimumTheRulesGiveWayAndSaySo) {
  // A cube's structure needs 12 triangles; a tetrahedron (4) is what the
  // topology allows, and the target is the user's.
  const Mesh cube = test::cube(4);
  Options o;
  o.proxies = 6;
  const Result r = approximate(cube, o);
  RemeshOptions ro;
  ro.target_faces = 4;
  const RemeshResult rm = remesh(cube, r, ro);
  EXPECT_TRUE(rm.target_reached);
  EXPECT_TRUE(rm.structure_relaxed);
  EXPECT_EQ(rm.mesh.num_faces(), 4u);
  expect_closed_manifold(rm.mesh, 2);
  // At 12 the rules hold.
  ro.target_faces = 12;
  const RemeshResult kept = remesh(cube, r, ro);
  EXPECT_FALSE(kept.structure_relaxed);
  EXPECT_EQ(kept.mesh.num_faces(), 12u);
}

TEST(Remesh, RoundedBoxMeetsTargetAndStaysClosedWithEveryAnchor) {
  const auto shape = test::rounded_box(1.0, 0.8, 0.6, 0.15, 14);
  Options o;
  o.proxies = shape.num_patches();
  const Result r = approximate(shape.mesh, o);
  const auto anchors = anchors_of(shape.mesh, r.labels);
  ASSERT_GE(anchors.size(), 8u);
  for (auto source : {RemeshSource::Input, RemeshSource::Projected})
    for (auto placement : {RemeshPlacement::Quadric, RemeshPlacement::OnProxies})
      for (bool paper : {false, true}) {
        RemeshOptions ro = paper ? RemeshOptions::paper(400) : RemeshOptions{};
        ro.target_faces = 400;
        ro.source = source;
        ro.placement = placement;
        const RemeshResult rm = remesh(shape.mesh, r, ro);
        SCOPED_TRACE(testing::Message() << "source " << int(source) << " placement " << int(placement)
                                        << " paper " << paper);
        EXPECT_TRUE(rm.target_reached);
        // Interior edges go two triangles at a time.
        EXPECT_LE(rm.mesh.num_faces(), 400u);
        EXPECT_GE(rm.mesh.num_faces(), 398u);
        expect_closed_manifold(rm.mesh, 2);
        expect_finite(rm.mesh);
        // Every anchor stays a vertex: exactly where it was in the paper's
        // variant (in the projected source on the projection of the input
        // anchor); near it after the fit otherwise.
        const Mesh src = source == RemeshSource::Projected ? project_vertices(shape.mesh, r) : shape.mesh;
        for (const Vector3d& a : anchors_of(src, r.labels))
          EXPECT_TRUE(has_vertex_at(rm.mesh, a, paper ? 1e-12 : 0.02)) << a.transpose();
        // 1128 -> 400 triangles for a box with edges rounded by r = 0.15,
        // each quarter-circle fillet cut into 3 or 4 flat strips. A flat
        // chamfer in place of a fillet misses the input's arc vertices by at
        // least r (cos 15° - cos 45°) = 0.0388 (3 strips; r (1 - cos 45°) =
        // 0.0439 with 4, and from the analytic arc). Measured at a6f5732:
        // 7e-15 from the input source (the strips are decimated along their
        // length only), 0.0084 (0.0131 paper) from the projected one. Bounds:
        // a tenth of the chamfer's error from the input, half from the
        // projection.
        const double chamfer = 0.15 * (std::cos(M_PI / 12) - std::cos(M_PI / 4));
        const double bound = (source == RemeshSource::Input ? 0.1 : 0.5) * chamfer;
        EXPECT_LT(hausdorff(shape.mesh, rm.mesh), bound) << "a chamfered fillet gives " << chamfer;
      }
}

TEST(Remesh, NonManifoldAndDegenerateInputIsHandled) {
  // Two cubes sharing one edge (a non-manifold edge with four triangles),
  // plus a zero-area triangle and a triangle with a repeated vertex.
  Mesh a = test::cube(3);
  Mesh b = test::translated(test::cube(3), Vector3d(1, 1, 0));
  Mesh m = test::concatenate(a, b);
  // Weld b's edge x = 1, y = 1 onto a's.
  std::map<std::tuple<double, double, double>, int> at;
  for (std::size_t v = 0; v < a.num_vertices(); ++v) at[{a.positions[v].x(), a.positions[v].y(), a.positions[v].z()}] = int(v);
  for (auto& t : m.triangles)
    for (int& v : t)
      if (v >= int(a.num_vertices())) {
        const auto& p = m.positions[v];
        if (auto it = at.find({p.x(), p.y(), p.z()}); it != at.end()) v = it->second;
      }
  const std::size_t welded_faces = m.num_faces();
  // A zero-area triangle on the cube's edge 0-1 (its third corner the edge's
  // midpoint), so that edge has three triangles; it was overwritten by the
  // next one before, and never reached the remesher.
  const int v0 = m.triangles[0][0], v1 = m.triangles[0][1];
  m.positions.push_back(0.5 * (m.positions[v0] + m.positions[v1]));
  m.triangles.push_back({v0, v1, int(m.positions.size()) - 1});  // zero area, attached
  m.triangles.push_back({v0, v0, v1});                           // repeated vertex
  const int n = int(m.positions.size());
  m.positions.push_back(Vector3d(2, 2, 2));
  m.positions.push_back(Vector3d(3, 3, 3));
  m.positions.push_back(Vector3d(4, 4, 4));
  m.triangles.push_back({n, n + 1, n + 2});  // zero area, collinear, isolated
  ASSERT_EQ(m.num_faces(), welded_faces + 3);
  {
    const auto& t = m.triangles[welded_faces];
    EXPECT_EQ((m.positions[t[1]] - m.positions[t[0]]).cross(m.positions[t[2]] - m.positions[t[0]]).norm(), 0.0);
  }
  Options o;
  o.proxies = 14;
  const Result r = approximate(m, o);
  RemeshOptions ro;
  ro.target_faces = 24;
  const RemeshResult rm = remesh(m, r, ro);
  expect_finite(rm.mesh);
  // Reached: a collapse of the shared edge removes its four triangles. The
  // input has welded_faces + 3 = 219 triangles: the result is coarser, at
  // the target (interior collapses go two triangles at a time, 20..24).
  EXPECT_TRUE(rm.target_reached);
  EXPECT_LE(rm.mesh.num_faces(), 24u);
  EXPECT_GE(rm.mesh.num_faces(), 20u);
  EXPECT_EQ(rm.face_region.size(), rm.mesh.num_faces());
  EXPECT_GT(rm.collapses, 0u);
  // Collapses that leave a triangle of zero area are refused, and the
  // attached zero-area triangle does not survive: every coarse triangle has
  // area, but for the isolated collinear one (the last triangle of its
  // component is never collapsed; it stays as it came).
  const auto isolated = [&](const Vector3d& p) {
    return p == m.positions[n] || p == m.positions[n + 1] || p == m.positions[n + 2];
  };
  int zero_area = 0;
  for (const auto& t : rm.mesh.triangles) {
    const Vector3d u = rm.mesh.positions[t[0]], v = rm.mesh.positions[t[1]], w = rm.mesh.positions[t[2]];
    if ((v - u).cross(w - u).norm() > 1e-9) continue;
    ++zero_area;
    EXPECT_TRUE(isolated(u) && isolated(v) && isolated(w)) << u.transpose() << " | " << v.transpose() << " | " << w.transpose();
  }
  EXPECT_LE(zero_area, 1);
  // Still near the two cubes (bounding-box diagonal 3): 0.15 of the diagonal
  // for the remesh (measured 0.306 at a6f5732: the shared edge's
  // neighbourhood), 0.25 for plain QEM (measured 0.550). Vertices sent far
  // off, or the far isolated triangle kept, would be beyond that.
  Mesh cubes = m;
  cubes.triangles.resize(welded_faces);
  EXPECT_LT(hausdorff(cubes, rm.mesh), 0.45);
  const Mesh q = simplify_qem(m, 24);
  expect_finite(q);
  EXPECT_LE(q.num_faces(), 26u);
  EXPECT_GE(q.num_faces(), 20u);
  EXPECT_LT(hausdorff(cubes, q), 0.75);
}

TEST(SimplifyQem, ClosedMeshReachesTargetAndStaysClosed) {
  const auto shape = test::capped_cylinder(0.5, 1.0, 20);
  const Mesh q = simplify_qem(shape.mesh, 300);
  EXPECT_LE(q.num_faces(), 300u);
  EXPECT_GE(q.num_faces(), 298u);
  expect_finite(q);
  expect_closed_manifold(q, 2);
  // 300 triangles on a cylinder of radius 0.5: about 50 segments around,
  // a sagitta of 0.5 (1 - cos(pi / 50)) = 1e-3; QEM stays below 1 % of r.
  EXPECT_LT(hausdorff(shape.mesh, q), 0.005);
}

TEST(SimplifyQem, OpenGridKeepsItsBorderAndReachesTarget) {
  const Mesh grid = test::height_field(30, 1.0, [](double x, double y) { return 0.1 * x * y; });
  const Mesh q = simplify_qem(grid, 50);
  EXPECT_LE(q.num_faces(), 50u);
  EXPECT_GE(q.num_faces(), 47u);
  // A saddle z = 0.1xy is ruled: 50 triangles hold it within 1 % of its size.
  EXPECT_LT(hausdorff(grid, q), 0.03);
}

}  // namespace
}  // namespace hvsa

namespace hvsa {
namespace {

// The regression tests of a74c5df (far from the origin, a mesh at or below
// the target left alone) are in regression_test.cpp.

TEST(Remesh, TargetReachedSaysWhetherTheCountIsAtMostTheTarget) {
  const Mesh cube = test::cube(4);
  Options o;
  o.proxies = 6;
  const Result r = approximate(cube, o);
  for (std::size_t target : {1, 12, 13, 40, 95, 200}) {
    RemeshOptions ro;
    ro.target_faces = target;
    const RemeshResult rm = remesh(cube, r, ro);
    EXPECT_EQ(rm.target_reached, rm.mesh.num_faces() <= target) << target;
  }
}

}  // namespace
}  // namespace hvsa
