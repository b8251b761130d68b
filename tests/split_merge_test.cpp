// HybridVsa::split and HybridVsa::merge: the energy change they return is a
// recomputation from scratch, the partition stays valid (docs/invariants.md),
// ids move as documented, and bad arguments throw.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <set>
#include <stdexcept>

#include "hvsa/approximate.h"
#include "proxies/metric.h"
#include "support/partition_invariants.h"
#include "support/shapes.h"

using namespace hvsa;
using Eigen::Vector3d;
using test::expect_partition_invariants;

namespace {

Options options(int k, Metric metric, bool planar) {
  Options o;
  o.proxies = k;
  o.metric = metric;
  if (planar) o.primitives = Primitives::only({ProxyType::Plane});
  return o;
}

// Total energy of a result, every face against its region's proxy, in input
// coordinates and without the engine's caches (invariant I5's sum).
double energy_from_scratch(const Mesh& mesh, const Result& r, Metric metric) {
  double total = 0;
  for (const Region& g : r.regions)
    for (int f : g.faces) {
      const auto& t = mesh.triangles[f];
      const Vector3d &p = mesh.positions[t[0]], &q = mesh.positions[t[1]], &s = mesh.positions[t[2]];
      const Vector3d c = (q - p).cross(s - p);
      const double a = 0.5 * c.norm();
      if (metric == Metric::L21) {
        const Vector3d n = a > 0 ? Vector3d(c.normalized()) : Vector3d::Zero();
        total += l21_error(g.proxy, n, (p + q + s) / 3.0, a, g.normal_flipped);
      } else {
        total += l2_error(g.proxy, p, q, s, a);
      }
    }
  return total;
}

// The returned change against the change of the energies from scratch:
// within 1e-9 of the change (or of the energy, when the change is tiny).
void expect_change_matches(double returned, double before, double after) {
  const double change = after - before;
  EXPECT_NEAR(returned, change, 1e-9 * std::max(std::abs(change), 1e-3 * std::max(before, after)))
      << "returned " << returned << ", from scratch " << change;
}

// Whether regions a and b (labels of the engine) share an edge.
bool regions_adjacent(const Mesh& mesh, const std::vector<int>& labels, int a, int b) {
  std::map<std::pair<int, int>, std::vector<int>> edges;
  for (std::size_t f = 0; f < mesh.num_faces(); ++f)
    for (int j = 0; j < 3; ++j) {
      int u = mesh.triangles[f][j], v = mesh.triangles[f][(j + 1) % 3];
      edges[{std::min(u, v), std::max(u, v)}].push_back(labels[f]);
    }
  for (const auto& [edge, ls] : edges)
    for (int x : ls)
      for (int y : ls)
        if (x == a && y == b) return true;
  return false;
}

HybridVsa converged(const Mesh& mesh, const Options& o) {
  HybridVsa vsa(mesh, o);
  vsa.initialize_seeds();
  vsa.run_to_convergence(100);
  if (o.primitives.types != Primitives::only({ProxyType::Plane}).types) {
    vsa.set_phase(2);
    vsa.run_to_convergence(100);
  }
  return vsa;
}

// Two patches of different shape: a cylinder strip and a plate that touches
// it along a line (two components, not welded), slightly noisy.
Mesh plate_and_cylinder() {
  Mesh strip = test::cylinder_strip(1.0, 1.5, 2.0, 12, 8);
  Mesh plate = test::plane_grid(8, Vector3d(1, 0, 0), Vector3d(1.5, 0, 0), Vector3d(0, 0, 2));
  // Noise: exact fits would leave energies of rounding size to compare.
  return test::with_noise(test::concatenate(strip, plate), 0.01, 7);
}

}  // namespace

class SplitMerge : public ::testing::TestWithParam<std::tuple<Metric, bool>> {};

TEST_P(SplitMerge, EnergyChangesMatchARecomputationAndInvariantsHold) {
  const auto [metric, planar] = GetParam();
  const Mesh mesh = planar ? test::cube(4) : plate_and_cylinder();
  Options o = options(planar ? 3 : 2, metric, planar);
  HybridVsa vsa = converged(mesh, o);
  // Split the largest region in three.
  std::vector<int> size(vsa.num_proxies(), 0);
  for (int l : vsa.labels()) ++size[l];
  const int region = int(std::max_element(size.begin(), size.end()) - size.begin());
  const int k = vsa.num_proxies();
  const std::vector<int> before_labels = vsa.labels();
  const double e0 = energy_from_scratch(mesh, vsa.result(), metric);
  const double split = vsa.split(region, 3);
  ASSERT_EQ(vsa.num_proxies(), k + 2);
  const double e1 = energy_from_scratch(mesh, vsa.result(), metric);
  expect_change_matches(split, e0, e1);
  // Planes: each part's closed-form plane beats the old one on its faces.
  // (Other types need not: the Occam margin may give a part a plane that a
  // slightly better cylinder loses to.)
  if (planar) {
    EXPECT_LE(split, 1e-9 * e0) << "a split refits each part: no more energy";
  }
  // Faces outside the region keep their ids; the region's go to it or to the new ids.
  for (std::size_t f = 0; f < mesh.num_faces(); ++f) {
    const int now = vsa.labels()[f];
    if (before_labels[f] != region) EXPECT_EQ(now, before_labels[f]);
    else EXPECT_TRUE(now == region || now >= k) << now;
  }
  o.proxies = k + 2;
  expect_partition_invariants(mesh, vsa.result(), o);

  // Merge two adjacent regions back, among them a new one.
  int a = -1;
  for (int i = 0; i < vsa.num_proxies() && a < 0; ++i)
    if (i != k && regions_adjacent(mesh, vsa.labels(), i, k)) a = i;
  ASSERT_GE(a, 0);
  const std::vector<int> mid_labels = vsa.labels();
  const double merge = vsa.merge(k, a);
  const double e2 = energy_from_scratch(mesh, vsa.result(), metric);
  expect_change_matches(merge, e1, e2);
  const int keep = std::min(a, k), gone = std::max(a, k);
  for (std::size_t f = 0; f < mesh.num_faces(); ++f) {
    const int l = mid_labels[f];
    EXPECT_EQ(vsa.labels()[f], l == gone ? keep : l > gone ? l - 1 : l) << "ids after a merge";
  }
  o.proxies = k + 1;
  expect_partition_invariants(mesh, vsa.result(), o);
  // A step after the moves keeps the engine consistent.
  vsa.run_to_convergence(20);
  expect_partition_invariants(mesh, vsa.result(), o);
}

INSTANTIATE_TEST_SUITE_P(MetricsAndTypes, SplitMerge,
                         ::testing::Combine(::testing::Values(Metric::L21, Metric::L2), ::testing::Bool()));

TEST(SplitMergeTest, SplitThenConvergeRecoversTheMissingPlane) {
  // A plate folded along x = 0 (z = max(0, x)), in one planar region: two
  // obvious patches in one region.
  const Mesh mesh = test::height_field(8, 1.0, [](double x, double) { return std::max(0.0, x); });
  Options o = options(1, Metric::L21, true);
  HybridVsa vsa = converged(mesh, o);
  const double before = vsa.energy();
  ASSERT_GT(before, 1e-3);
  const double change = vsa.split(0, 2);
  EXPECT_LT(change, 0);
  vsa.run_to_convergence(50);
  EXPECT_LT(vsa.energy(), 1e-9 * before) << "two sides, two planes";
  o.proxies = 2;
  expect_partition_invariants(mesh, vsa.result(), o);
}

TEST(SplitMergeTest, PreconditionsAreChecked) {
  const Mesh mesh = test::cube(2);
  HybridVsa vsa(mesh, options(6, Metric::L21, true));
  EXPECT_THROW(vsa.split(0, 2), std::logic_error) << "before seeds";
  vsa.initialize_seeds();
  vsa.run_to_convergence(20);
  const int faces_of_0 = int(std::count(vsa.labels().begin(), vsa.labels().end(), 0));
  EXPECT_THROW(vsa.split(-1, 2), std::invalid_argument);
  EXPECT_THROW(vsa.split(6, 2), std::invalid_argument);
  EXPECT_THROW(vsa.split(0, 1), std::invalid_argument);
  EXPECT_THROW(vsa.split(0, faces_of_0 + 1), std::invalid_argument);
  EXPECT_THROW(vsa.merge(0, 0), std::invalid_argument);
  EXPECT_THROW(vsa.merge(0, 6), std::invalid_argument);
  // Six sides, six regions: each side has one opposite it shares no edge with.
  int a = -1, b = -1;
  for (int i = 0; i < 6; ++i)
    for (int j = i + 1; j < 6; ++j)
      if (!regions_adjacent(mesh, vsa.labels(), i, j)) a = i, b = j;
  ASSERT_GE(b, 0) << "six regions on a cube, each adjacent to every other";
  EXPECT_THROW(vsa.merge(a, b), std::invalid_argument);
  EXPECT_EQ(vsa.num_proxies(), 6) << "a refused move changes nothing";
  // A split into as many parts as the region has faces is allowed.
  const double change = vsa.split(0, faces_of_0);
  EXPECT_TRUE(std::isfinite(change));
  Options o = options(6 + faces_of_0 - 1, Metric::L21, true);
  expect_partition_invariants(mesh, vsa.result(), o);
}
