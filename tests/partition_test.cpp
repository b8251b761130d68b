// Invariants of the variational partition on generated and real meshes.
#include <gtest/gtest.h>

#include <algorithm>
#include <limits>
#include <map>
#include <numeric>
#include <set>

#include "hvsa/approximate.h"
#include "hvsa/errors.h"
#include "mesh/face_data.h"
#include "proxies/plane.h"
#include "proxies/metric.h"
#include "hvsa/io.h"
#include "support/meshes.h"
#include "support/shapes.h"

using namespace hvsa;
using Eigen::Vector3d;

namespace {

// Independent check of the energy from the labels alone: refit each region
// and sum eq. (2) / eq. (1) face by face.
double energy_of_labels(const Mesh& mesh, const std::vector<int>& labels, Metric metric) {
  const FaceData d = compute_face_data(mesh);
  const int k = *std::max_element(labels.begin(), labels.end()) + 1;
  std::vector<std::vector<int>> regions(k);
  for (std::size_t f = 0; f < labels.size(); ++f) regions[labels[f]].push_back(int(f));
  double total = 0;
  for (const auto& r : regions) {
    const PlaneMoments m = plane_moments(d, r);
    const Plane p = metric == Metric::L21 ? fit_plane_l21(m) : fit_plane_l2(m);
    for (int f : r) {
      if (metric == Metric::L21) {
        total += l21_error(p, d.normal[f], d.barycenter[f], d.area[f]);
      } else {
        const auto& t = d.triangles[f];
        total += l2_error(p, d.positions[t[0]], d.positions[t[1]], d.positions[t[2]], d.area[f]);
      }
    }
  }
  return total;
}

// Edge-connected, by a union-find over shared edges within each region.
bool regions_connected(const Mesh& mesh, const std::vector<int>& labels) {
  std::vector<int> parent(mesh.num_faces());
  std::iota(parent.begin(), parent.end(), 0);
  auto find = [&](int x) {
    while (parent[x] != x) x = parent[x] = parent[parent[x]];
    return x;
  };
  std::map<std::pair<int, int>, std::vector<int>> edges;
  for (std::size_t f = 0; f < mesh.num_faces(); ++f)
    for (int k = 0; k < 3; ++k) {
      int u = mesh.triangles[f][k], v = mesh.triangles[f][(k + 1) % 3];
      if (u != v) edges[{std::min(u, v), std::max(u, v)}].push_back(int(f));
    }
  for (const auto& [e, fs] : edges)
    for (std::size_t i = 1; i < fs.size(); ++i)
      if (labels[fs[0]] == labels[fs[i]]) parent[find(fs[0])] = find(fs[i]);
  std::map<int, int> root_of_region;
  for (std::size_t f = 0; f < mesh.num_faces(); ++f) {
    auto [it, inserted] = root_of_region.emplace(labels[f], find(int(f)));
    if (!inserted && it->second != find(int(f))) return false;
  }
  return true;
}

void expect_valid_partition(const Mesh& mesh, const Result& r, int k, Metric metric) {
  ASSERT_EQ(r.labels.size(), mesh.num_faces());
  ASSERT_EQ(int(r.regions.size()), k);
  std::set<int> ids(r.labels.begin(), r.labels.end());
  EXPECT_EQ(int(ids.size()), k) << "exactly k non-empty regions";
  EXPECT_EQ(*ids.begin(), 0);
  EXPECT_EQ(*ids.rbegin(), k - 1) << "ids contiguous";
  for (int i = 0; i < k; ++i) EXPECT_EQ(r.regions[i].id, i);
  EXPECT_TRUE(regions_connected(mesh, r.labels));
  for (std::size_t i = 1; i < r.energy_history.size(); ++i)
    EXPECT_LE(r.energy_history[i], r.energy_history[i - 1]) << "iteration " << i;
  const double check = energy_of_labels(mesh, r.labels, metric);
  EXPECT_NEAR(r.energy, check, 1e-9 * std::max(1.0, check));
  EXPECT_TRUE(std::isfinite(r.energy));
}

// The planar engine of CSAD04: every region a plane.
Options planar(int k) {
  Options o;
  o.proxies = k;
  o.primitives = {true, false, false, false};
  return o;
}

Mesh load(const std::string& name) {
  const std::string path = test::find_mesh(name);
  if (path.empty()) throw std::runtime_error(name + " not found in " + test::mesh_search_path());
  return read_mesh(path);
}

}  // namespace

TEST(Partition, CubeGivesSixPlanes) {
  for (const Seeding seeding : {Seeding::Hierarchical, Seeding::Farthest, Seeding::Random}) {
    const Mesh m = test::cube(4);
    Options o = planar(6);
    o.seeding = seeding;
    const Result r = approximate(m, o);
    expect_valid_partition(m, r, 6, Metric::L21);
    EXPECT_NEAR(r.energy, 0.0, 1e-9) << "seeding " << int(seeding);
    for (const auto& g : r.regions) EXPECT_NEAR(g.area, 1.0, 1e-9);
  }
}

TEST(Partition, TwelveTriangleCubeGivesSixPlanes) {
  // The reference VSA caps k at #faces/3 and cannot do this.
  const Mesh m = test::cube(1);
  Options o = planar(6);
  const Result r = approximate(m, o);
  expect_valid_partition(m, r, 6, Metric::L21);
  EXPECT_NEAR(r.energy, 0.0, 1e-12);
}

TEST(Partition, OpenCubeGivesFivePlanes) {
  const Mesh m = test::cube(4, true);
  for (Metric metric : {Metric::L21, Metric::L2}) {
    Options o = planar(5);
    o.metric = metric;
    const Result r = approximate(m, o);
    expect_valid_partition(m, r, 5, metric);
    EXPECT_NEAR(r.energy, 0.0, 1e-9);
  }
}

TEST(Partition, CgalCubeMeshes) {
  for (const char* name : {"cube.off", "cube-meshed.off"}) {
    const Mesh m = load(name);
    Options o = planar(6);
    const Result r = approximate(m, o);
    expect_valid_partition(m, r, 6, Metric::L21);
    EXPECT_NEAR(r.energy, 0.0, 1e-9) << name;
  }
}

TEST(Partition, EveryComponentGetsARegion) {
  const Mesh m = test::concatenate(test::cube(2), test::translated(test::cube(2), Vector3d(5, 0, 0)));
  Options o = planar(1);
  EXPECT_THROW(approximate(m, o), InputError);
  try {
    approximate(m, o);
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("connected components (2)"), std::string::npos) << e.what();
  }
  o.proxies = 12;
  const Result r = approximate(m, o);
  expect_valid_partition(m, r, 12, Metric::L21);
  EXPECT_NEAR(r.energy, 0.0, 1e-9);
}

TEST(Partition, RejectsBadK) {
  const Mesh m = test::cube(1);
  Options o = planar(0);
  EXPECT_THROW(approximate(m, o), UsageError);
  o.proxies = 13;
  EXPECT_THROW(approximate(m, o), InputError);
  o.proxies = 12;
  const Result r = approximate(m, o);
  expect_valid_partition(m, r, 12, Metric::L21);
  Mesh empty;
  o.proxies = 1;
  EXPECT_THROW(approximate(empty, o), InputError);
}

TEST(Partition, RejectsOutOfRangeFitOptions) {
  const Mesh m = test::cube(1);
  const auto throws = [&](auto change) {
    Options o;
    o.proxies = 6;
    change(o);
    EXPECT_THROW(approximate(m, o), UsageError);
  };
  throws([](Options& o) { o.curvature_rings = 0; });
  throws([](Options& o) { o.teleport_batch = -1; });
  throws([](Options& o) { o.fit.max_radius_ratio = 0; });
  throws([](Options& o) { o.fit.max_radius_ratio = std::numeric_limits<double>::infinity(); });
  throws([](Options& o) { o.fit.max_axis_spread = std::numeric_limits<double>::quiet_NaN(); });
  throws([](Options& o) { o.fit.max_axis_spread = 1.5; });
}

TEST(Partition, DegenerateFacesAndNonManifoldEdges) {
  // A cube plus a zero-area face and a fin on one edge (non-manifold), plus an
  // isolated collapsed face.
  Mesh m = test::cube(2);
  const int a = m.triangles[0][0], b = m.triangles[0][1];
  m.positions.push_back(Vector3d(0.5, 0.5, -3));
  m.triangles.push_back({a, b, int(m.positions.size()) - 1});  // fin
  m.triangles.push_back({a, b, a});                            // collapsed
  m.positions.push_back(Vector3d(9, 9, 9));
  const int lone = int(m.positions.size()) - 1;
  m.triangles.push_back({lone, lone, lone});                   // isolated, no area
  Options o = planar(7);
  const Result r = approximate(m, o);
  ASSERT_EQ(r.labels.size(), m.num_faces());
  EXPECT_EQ(r.components, 1);
  std::set<int> ids(r.labels.begin(), r.labels.end());
  EXPECT_EQ(int(ids.size()), 7);
  EXPECT_TRUE(std::isfinite(r.energy));
  EXPECT_NEAR(r.energy, 0.0, 1e-9) << "6 sides + the fin are planes";
}

TEST(Partition, HugeCoordinatesKeepPrecision) {
  const Mesh m = test::translated(test::cube(3), Vector3d(1e8, -1e8, 1e8));
  Options o = planar(6);
  o.metric = Metric::L2;
  const Result r = approximate(m, o);
  expect_valid_partition(m, r, 6, Metric::L2);
  EXPECT_NEAR(r.energy, 0.0, 1e-6);
  for (const auto& g : r.regions) EXPECT_NEAR(g.area, 1.0, 1e-6);
}

TEST(Partition, SameSeedSameLabels) {
  const Mesh m = load("fandisk.off");
  for (const Seeding seeding : {Seeding::Hierarchical, Seeding::Random}) {
    Options o = planar(24);
    o.seeding = seeding;
    o.seed = 42;
    const Result a = approximate(m, o), b = approximate(m, o);
    EXPECT_EQ(a.labels, b.labels);
    EXPECT_EQ(a.energy, b.energy);
  }
}

struct RealCase {
  const char* mesh;
  int k;
  Metric metric;
  Seeding seeding;
};

class RealMeshPartition : public ::testing::TestWithParam<RealCase> {};

TEST_P(RealMeshPartition, Invariants) {
  const RealCase c = GetParam();
  const Mesh m = load(c.mesh);
  Options o = planar(c.k);
  o.metric = c.metric;
  o.seeding = c.seeding;
  const Result r = approximate(m, o);
  expect_valid_partition(m, r, c.k, c.metric);
  // Lloyd iteration and teleports improved on the seeding.
  ASSERT_FALSE(r.energy_history.empty());
}

INSTANTIATE_TEST_SUITE_P(
    Meshes, RealMeshPartition,
    ::testing::Values(RealCase{"fandisk.off", 24, Metric::L21, Seeding::Hierarchical},
                      RealCase{"fandisk.off", 150, Metric::L21, Seeding::Hierarchical},
                      RealCase{"fandisk.off", 24, Metric::L2, Seeding::Farthest},
                      RealCase{"mech-holes-shark.off", 30, Metric::L21, Seeding::Random},
                      RealCase{"couplingdown.off", 40, Metric::L2, Seeding::Hierarchical},
                      RealCase{"anchor_dense.off", 30, Metric::L21, Seeding::Farthest}));

TEST(Partition, BatchedTeleportsKeepAllOrNothing) {
  // teleport(count) either lowers the energy with every move kept, or leaves
  // the partition exactly as it was; k regions, all connected, either way.
  const Mesh m = load("fandisk.off");
  for (const int count : {2, 8, 30}) {
    Options o = planar(150);
    HybridVsa vsa(m, o);
    vsa.initialize_seeds();
    vsa.run_to_convergence(o.max_iterations);
    const double before = vsa.energy();
    const std::vector<int> labels = vsa.labels();
    const int kept = vsa.teleport(count);
    EXPECT_GE(kept, 0);
    EXPECT_LE(kept, count);
    if (kept > 0) {
      EXPECT_LT(vsa.energy(), before) << count;
    } else {
      EXPECT_EQ(vsa.energy(), before) << count;
      EXPECT_EQ(vsa.labels(), labels) << count;
    }
    expect_valid_partition(m, vsa.result(), 150, o.metric);
  }
  // Through approximate(), batches first then single teleports.
  for (const Metric metric : {Metric::L21, Metric::L2}) {
    Options o = planar(150);
    o.metric = metric;
    o.teleport_batch = 8;
    const Result r = approximate(m, o);
    expect_valid_partition(m, r, 150, metric);
    EXPECT_GT(r.teleports, 0);
  }
}

TEST(Partition, PolygonsStayWholeAndCountAsOneFace) {
  // A cube of 24 quads, each cut into two triangles: regions are made of
  // whole quads, and k counts quads (regression: k was checked against
  // triangles and a quad could be split between regions).
  Mesh m = test::cube(2);
  m.source_face.resize(m.num_faces());
  for (std::size_t t = 0; t < m.num_faces(); ++t) m.source_face[t] = int(t / 2);
  m.input_face_count = m.num_faces() / 2;
  for (const Seeding seeding : {Seeding::Hierarchical, Seeding::Farthest, Seeding::Random}) {
    for (int k : {6, 13, 24}) {
      Options o = planar(k);
      o.seeding = seeding;
      const Result r = approximate(m, o);
      expect_valid_partition(m, r, k, Metric::L21);
      for (std::size_t t = 0; t < m.num_faces(); t += 2) EXPECT_EQ(r.labels[t], r.labels[t + 1]);
    }
  }
  EXPECT_THROW(approximate(m, planar(25)), InputError);
}
