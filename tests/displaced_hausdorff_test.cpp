// DisplacedHausdorff (the tolerance search's fast measure) gives what
// measure_distance gives from vertices and edge midpoints alone, on vertex
// projections, noise, collapsed faces and meshes far from the origin, with
// far fewer closest-point queries where the displacement bounds the distance.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <stdexcept>
#include <string>

#include "hvsa/approximate.h"
#include "hvsa/distance.h"
#include "hvsa/io.h"
#include "hvsa/projection.h"
#include "measure/displaced_hausdorff.h"
#include "support/shapes.h"

namespace {

using Eigen::Vector3d;
using hvsa::Mesh;
namespace t = hvsa::test;

double reference(const Mesh& a, const Mesh& b) {
  hvsa::DistanceOptions o;
  o.samples = 0;
  return hvsa::measure_distance(a, b, o).hausdorff;
}

// Vertices plus midpoints of the edges of faces of positive area, both sides.
std::size_t all_samples(const Mesh& m) {
  std::vector<std::pair<int, int>> edges;
  std::vector<char> used(m.positions.size(), 0);
  for (const auto& f : m.triangles) {
    if ((m.positions[f[1]] - m.positions[f[0]]).cross(m.positions[f[2]] - m.positions[f[0]]).norm() == 0) continue;
    for (int k = 0; k < 3; ++k) {
      used[f[k]] = 1;
      edges.emplace_back(std::min(f[k], f[(k + 1) % 3]), std::max(f[k], f[(k + 1) % 3]));
    }
  }
  std::sort(edges.begin(), edges.end());
  edges.erase(std::unique(edges.begin(), edges.end()), edges.end());
  return std::count(used.begin(), used.end(), 1) + edges.size();
}

// Equal within the rounding of the closest-point queries (relative 1e-12).
void expect_same(const Mesh& a, const Mesh& b, double* query_share = nullptr) {
  hvsa::detail::DisplacedHausdorff fast(a);
  const double got = fast(b), want = reference(a, b);
  EXPECT_NEAR(got, want, 1e-12 * (1 + want)) << "displaced " << got << " against measure_distance " << want;
  if (query_share) *query_share = double(fast.last_queries()) / double(all_samples(a) + all_samples(b));
}

TEST(DisplacedHausdorff, AVertexProjectionOfFandiskMeasuresAsMeasureDistanceWithFewQueries) {
  const std::string path = std::string(HVSA_CGAL_MESHES) + "/fandisk.off";
  if (!std::filesystem::exists(path)) GTEST_SKIP() << "CGAL's fandisk.off not installed (libcgal-demo)";
  const Mesh mesh = hvsa::read_mesh(path);
  for (int k : {6, 24}) {
    hvsa::Options o;  // planes: a projection as good as any here, and quick under the sanitizers
    o.proxies = k;
    o.primitives = hvsa::Primitives::only({hvsa::ProxyType::Plane});
    const Mesh projected = hvsa::project_vertices(mesh, hvsa::approximate(mesh, o));
    double share = 1;
    expect_same(mesh, projected, &share);
    // The projection moves vertices about along the normal: the bounds are
    // tight, and only the few samples near the largest distance are queried.
    EXPECT_LT(share, 0.2) << "k " << k << ": queried " << share << " of the samples";
  }
}

TEST(DisplacedHausdorff, NoiseOnASphereCapMeasuresAsMeasureDistance) {
  const Mesh cap = t::sphere_cap(Vector3d(0.1, 0.2, 0.3), 1.5, 2.0, 12, 24);
  for (double sigma : {1e-4, 1e-2, 0.2}) expect_same(cap, t::with_noise(cap, sigma, 3));
}

TEST(DisplacedHausdorff, ZeroAreaFacesOnEitherSideMeasureAsMeasureDistance) {
  // Vertex 12 of the 5 x 5 grid moved onto vertex 13: two faces lose their
  // area. Then a whole fan collapsed to its centre, which leaves the
  // centre on no face of positive area, all lifted far above the grid.
  Mesh grid = t::plane_grid(4, Vector3d(-1, -1, 0), Vector3d(2, 0, 0), Vector3d(0, 2, 0));
  Mesh moved = grid;
  moved.positions[12] = moved.positions[13];
  moved.positions[12].z() = 0.3;
  moved.positions[13].z() = 0.3;
  expect_same(grid, moved);
  Mesh fan = grid;
  for (int v : {6, 7, 8, 11, 13, 16, 17, 18}) fan.positions[v] = fan.positions[12] + Vector3d(0, 0, 5);
  fan.positions[12].z() = 5;
  expect_same(grid, fan);
  expect_same(fan, grid);
}

TEST(DisplacedHausdorff, AFaceCollapsedAwayFromTheSurfaceIsMeasuredNotBoundedByItsShortMove) {
  // A 20 x 20 grid lifted by 0.3 (every sample 0.3 away, more samples than
  // one batch of queries) and a small triangle 10 away collapsed to its
  // centre: its corners moved 0.01 but the moved copy has no surface there,
  // so their distance is 10, not at most 0.01.
  Mesh a = t::plane_grid(20, Vector3d(0, 0, 0), Vector3d(1, 0, 0), Vector3d(0, 1, 0));
  const int first = static_cast<int>(a.positions.size());
  const Vector3d c(0.5, 0.5, 10);
  for (int k = 0; k < 3; ++k)
    a.positions.push_back(c + 0.01 * Vector3d(std::cos(2.1 * k), std::sin(2.1 * k), 0));
  a.triangles.push_back({first, first + 1, first + 2});
  Mesh b = a;
  for (int v = 0; v < first; ++v) b.positions[v].z() += 0.3;
  for (int k = 0; k < 3; ++k) b.positions[first + k] = c;
  expect_same(a, b);
  EXPECT_GT(reference(a, b), 9.0);
}

TEST(DisplacedHausdorff, FarFromTheOriginTheNumbersScale) {
  const Mesh cap = t::sphere_cap(Vector3d::Zero(), 1.0, 1.2, 10, 20);
  const Vector3d far(3e6, -2e6, 1e6);
  expect_same(t::translated(cap, far), t::translated(t::with_noise(cap, 1e-3, 5), far));
}

TEST(DisplacedHausdorff, OtherTrianglesAreRefused) {
  const Mesh grid = t::plane_grid(2, Vector3d::Zero(), Vector3d(1, 0, 0), Vector3d(0, 1, 0));
  Mesh other = grid;
  std::swap(other.triangles[0][0], other.triangles[0][1]);
  hvsa::detail::DisplacedHausdorff fast(grid);
  EXPECT_THROW(fast(other), std::invalid_argument);
}

}  // namespace
