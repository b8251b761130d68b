// Invariants of the variational partition on generated and real meshes.
#include <gtest/gtest.h>

#include <algorithm>
#include <limits>
#include <map>
#include <numeric>
#include <set>

#include "hvsa/approximate.h"
#include "hvsa/errors.h"
#include "hvsa/io.h"
#include "proxies/metric.h"
#include "support/meshes.h"
#include "support/partition_invariants.h"
#include "support/cad_shapes.h"
#include "support/shapes.h"
#include "vsa/engine.h"
#include "vsa/seeding.h"

using namespace hvsa;
using Eigen::Vector3d;
using test::expect_partition_invariants;

namespace {

// The planar engine of CSAD04: every region a plane.
Options planar(int k) {
  Options o;
  o.proxies = k;
  o.primitives = hvsa::Primitives::only({hvsa::ProxyType::Plane});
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
    expect_partition_invariants(m, r, o);
    EXPECT_NEAR(r.energy, 0.0, 1e-9) << "seeding " << int(seeding);
    for (const auto& g : r.regions) EXPECT_NEAR(g.area, 1.0, 1e-9);
  }
}

TEST(Partition, TwelveTriangleCubeGivesSixPlanes) {
  // The reference VSA caps k at #faces/3 and cannot do this.
  const Mesh m = test::cube(1);
  Options o = planar(6);
  const Result r = approximate(m, o);
  expect_partition_invariants(m, r, o);
  EXPECT_NEAR(r.energy, 0.0, 1e-12);
}

TEST(Partition, OpenCubeGivesFivePlanes) {
  const Mesh m = test::cube(4, true);
  for (Metric metric : {Metric::L21, Metric::L2}) {
    Options o = planar(5);
    o.metric = metric;
    const Result r = approximate(m, o);
    expect_partition_invariants(m, r, o);
    EXPECT_NEAR(r.energy, 0.0, 1e-9);
  }
}

TEST(Partition, CgalCubeMeshes) {
  for (const char* name : {"cube.off", "cube-meshed.off"}) {
    const Mesh m = load(name);
    Options o = planar(6);
    const Result r = approximate(m, o);
    expect_partition_invariants(m, r, o);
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
  expect_partition_invariants(m, r, o);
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
  expect_partition_invariants(m, r, o);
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
  expect_partition_invariants(m, r, o);
  EXPECT_EQ(r.components, 1);
  EXPECT_NEAR(r.energy, 0.0, 1e-9) << "6 sides + the fin are planes";
}

TEST(Partition, HugeCoordinatesKeepPrecision) {
  const Mesh m = test::translated(test::cube(3), Vector3d(1e8, -1e8, 1e8));
  Options o = planar(6);
  o.metric = Metric::L2;
  const Result r = approximate(m, o);
  expect_partition_invariants(m, r, o);
  EXPECT_NEAR(r.energy, 0.0, 1e-6);
  for (const auto& g : r.regions) EXPECT_NEAR(g.area, 1.0, 1e-6);
}

// Under L2,1 the engine's plane has its faces' mean normal, which does not
// see where the faces lie; the plane delivered is the L2 plane. A sheet
// flat but for a lip along one side (z = 4 (x - 0.875) for x > 0.875), one
// region, as on a scanned part where a region takes a row of fillet faces: the
// delivered plane's L2 energy is the closed-form optimum's (within 1e-9),
// and the mean-normal plane through the area centroid has 1.65 times it
// (over 1.5 asserted).
TEST(Partition, DeliveredPlaneUnderL21IsTheDistancePlane) {
  const Mesh m = test::height_field(24, 1.0, [](double x, double) { return x > 0.875 ? 4 * (x - 0.875) : 0.0; });
  Options o = planar(1);
  o.metric = Metric::L21;
  const Result r = approximate(m, o);
  ASSERT_EQ(r.regions.size(), 1u);
  ASSERT_TRUE(std::holds_alternative<Plane>(r.regions[0].proxy));
  std::vector<int> all(m.num_faces());
  std::iota(all.begin(), all.end(), 0);
  Vector3d sum = Vector3d::Zero(), centroid = Vector3d::Zero();
  double area = 0;
  auto l2_of = [&](const Proxy& p) { return test::l2_energy_of(m, all, p); };
  for (int f : all) {
    const auto& t = m.triangles[f];
    const double a = test::invariants_detail::face_area(m, f);
    sum += a * test::invariants_detail::face_normal(m, f);
    centroid += a * (m.positions[t[0]] + m.positions[t[1]] + m.positions[t[2]]) / 3.0;
    area += a;
  }
  const Plane mean_normal{centroid / area, sum.normalized()};
  const double best = test::best_plane_energy(m, all, Metric::L2, m.positions[0]);
  const double delivered = l2_of(r.regions[0].proxy);
  EXPECT_NEAR(delivered, best, 1e-9 * best);
  EXPECT_GT(l2_of(mean_normal), 1.5 * delivered) << l2_of(mean_normal) / delivered;
  // Oriented like the faces.
  EXPECT_GT(std::get<Plane>(r.regions[0].proxy).normal.dot(sum), 0);
  // The engine's own energy is the mean-normal plane's, the lower under L2,1.
  EXPECT_LT(r.partition_energy, r.energy);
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
  /// Required E(after seeding) / E(final): half the measured gain,
  /// 1 + (measured - 1) / 2, the measured ratio (at a6f5732) in the comment.
  double gain;
};

class RealMeshPartition : public ::testing::TestWithParam<RealCase> {};

TEST_P(RealMeshPartition, InvariantsAndImprovementOverSeeding) {
  const RealCase c = GetParam();
  const Mesh m = load(c.mesh);
  Options o = planar(c.k);
  o.metric = c.metric;
  o.seeding = c.seeding;
  const Result r = approximate(m, o);
  expect_partition_invariants(m, r, o);
  // Lloyd iteration and teleports improved on the seeding: the energy right
  // after seeding (the same seeding approximate() starts from: same options,
  // deterministic) is at least c.gain x the engine's final one (see
  // RealCase::gain; Result::energy is that of the planes polished by
  // distance, which under L2,1 is higher).
  HybridVsa seeded(m, o);
  seeded.initialize_seeds();
  const double after_seeding = seeded.energy();
  EXPECT_LT(r.partition_energy * c.gain, after_seeding)
      << c.mesh << " k " << c.k << ": final " << r.partition_energy << " after seeding " << after_seeding
      << " (ratio " << after_seeding / r.partition_energy << ")";
}

INSTANTIATE_TEST_SUITE_P(
    Meshes, RealMeshPartition,
    ::testing::Values(RealCase{"fandisk.off", 24, Metric::L21, Seeding::Hierarchical, 2.6},  // 4.20
                      RealCase{"fandisk.off", 150, Metric::L21, Seeding::Hierarchical, 1.34},  // 1.686
                      RealCase{"fandisk.off", 24, Metric::L2, Seeding::Farthest, 1.27},  // 1.553
                      RealCase{"mech-holes-shark.off", 30, Metric::L21, Seeding::Random, 1.16},  // 1.322
                      RealCase{"couplingdown.off", 40, Metric::L2, Seeding::Hierarchical, 1.6},  // 2.223
                      RealCase{"anchor_dense.off", 30, Metric::L21, Seeding::Farthest, 1.015}));  // 1.030

TEST(Partition, BatchedTeleportsKeepAllOrNothing) {
  // teleport(count) either lowers the energy with every move kept, or leaves
  // the partition exactly as it was; k regions, all connected, either way.
  const Mesh m = load("fandisk.off");
  for (const int count : {2, 8, 30}) {
    Options o = planar(150);
    HybridVsa vsa(m, o);
    vsa.initialize_seeds();
    vsa.run_to_convergence(o.planar.max_iterations);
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
    expect_partition_invariants(m, vsa.result(), o);
  }
  // Through approximate(), batches first then single teleports.
  for (const Metric metric : {Metric::L21, Metric::L2}) {
    Options o = planar(150);
    o.metric = metric;
    o.teleport_batch = 8;
    const Result r = approximate(m, o);
    expect_partition_invariants(m, r, o);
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
      expect_partition_invariants(m, r, o);
      for (std::size_t t = 0; t < m.num_faces(); t += 2) EXPECT_EQ(r.labels[t], r.labels[t + 1]);
    }
  }
  EXPECT_THROW(approximate(m, planar(25)), InputError);
}

namespace {

// What run_to_convergence() promises (hvsa/approximate.h, Options): steps
// until a new lowest energy gains <= tolerance of the one before, or more
// than `patience` steps in a row bring no new lowest energy, or
// `max_iterations`; the partition kept is the lowest seen (a step that
// raises the energy is undone). Given the energies E0 (before) and e_1..e_n
// of the steps, returns the number of steps it takes and the energy it keeps.
struct Expected {
  int steps;
  double kept;
  bool by_patience;
  bool converged;  // stopped by the tolerance or the patience, not the cap
};
Expected expected_convergence(double e0, const std::vector<double>& e, double tolerance, int patience) {
  double best = e0;
  int misses = 0;
  for (std::size_t i = 0; i < e.size(); ++i) {
    if (e[i] < best) {
      const double gain = best - e[i], previous = best;
      best = e[i];
      misses = 0;
      if (gain <= tolerance * previous) return {int(i) + 1, best, false, true};
    } else if (++misses > patience) {
      return {int(i) + 1, best, true, true};
    }
  }
  return {int(e.size()), best, false, false};
}

}  // namespace

TEST(Partition, StepEnergyMatchesItsPartitionAndConvergenceKeepsTheLowest) {
  // Replaces "the recorded energies never rise", which held by construction
  // (only new bests are recorded). Two engines with the same options run the
  // same steps (deterministic): one through run_to_convergence(), one step by
  // step. Every step's energy is that of its own partition, recomputed from
  // labels and proxies (I5), with planes fitted to the step's labels (I6);
  // run_to_convergence() takes exactly the steps its stopping rule allows and
  // keeps the lowest energy seen (it may be before the last step).
  int by_patience = 0, cases = 0;
  for (const char* name : {"fandisk.off", "mech-holes-shark.off"})
    for (const Metric metric : {Metric::L21, Metric::L2})
      for (const Seeding seeding : {Seeding::Hierarchical, Seeding::Random}) {
        const Mesh m = load(name);
        Options o = planar(20);
        o.metric = metric;
        o.seeding = seeding;
        o.seed = 7;
        o.planar.tolerance = 1e-6;  // long enough runs that a greedy step misses
        SCOPED_TRACE(testing::Message() << name << " metric " << int(metric) << " seeding " << int(seeding));
        HybridVsa converged(m, o), stepped(m, o);
        converged.initialize_seeds();
        stepped.initialize_seeds();
        const double e0 = converged.energy();
        ASSERT_EQ(stepped.energy(), e0);
        const int it0 = converged.iterations();
        const int cap = 60;
        const bool stopped = converged.run_to_convergence(cap);
        const int steps = converged.iterations() - it0;
        std::vector<double> energies;
        for (int i = 0; i < cap; ++i) {
          const double e = stepped.step();
          EXPECT_EQ(e, stepped.energy());
          energies.push_back(e);
          if (i < 3 || i + 1 == steps) expect_partition_invariants(m, stepped.result(), o);
        }
        const Expected want = expected_convergence(e0, energies, o.planar.tolerance, o.planar.patience);
        EXPECT_EQ(steps, want.steps);
        EXPECT_EQ(stopped, want.converged);
        EXPECT_EQ(converged.energy(), want.kept) << "not the lowest energy seen";
        expect_partition_invariants(m, converged.result(), o);
        by_patience += want.by_patience && want.kept < energies[want.steps - 1];
        ++cases;
      }
  // The undo was exercised: some run ended on steps above its lowest energy.
  EXPECT_GT(by_patience, 0) << "of " << cases;
}

TEST(Partition, TeleportReseedsAtTheWorstFace) {
  // HybridVsa::teleport(): the cheapest adjacent pair is merged and the freed
  // proxy re-seeded at the worst face of the worst region. On a cube of six
  // planes a random seeding that converged with two seeds on one side leaves
  // a side without its own proxy; the worst region holds (part of) it, and
  // its worst face (largest error, near-ties to the face farthest from the
  // region's face of least error density) is on that side. Found from the
  // public result: errors of the faces against the regions' proxies.
  const Mesh m = test::cube(4);
  int tried = 0;
  for (std::uint64_t seed = 0; seed < 200 && tried < 3; ++seed) {
    Options o = planar(6);
    o.seeding = Seeding::Random;
    o.seed = seed;
    o.relaxations = 0;
    HybridVsa vsa(m, o);
    vsa.initialize_seeds();
    vsa.run_to_convergence(o.planar.max_iterations);
    if (vsa.energy() < 1e-6) continue;
    ++tried;
    const Result before = vsa.result();
    expect_partition_invariants(m, before, o);
    // Per-face errors and the worst region (>= 2 faces).
    std::vector<double> error(m.num_faces()), area(m.num_faces());
    std::vector<Vector3d> centre(m.num_faces());
    for (std::size_t f = 0; f < m.num_faces(); ++f) {
      const auto& t = m.triangles[f];
      const Vector3d a = m.positions[t[0]], b = m.positions[t[1]], c = m.positions[t[2]];
      const Vector3d n = (b - a).cross(c - a);
      area[f] = 0.5 * n.norm();
      centre[f] = (a + b + c) / 3.0;
      const Region& g = before.regions[before.labels[f]];
      error[f] = l21_error(g.proxy, n.normalized(), centre[f], area[f], g.normal_flipped);
    }
    int worst = -1;
    for (const Region& g : before.regions)
      if (g.faces.size() >= 2 && (worst < 0 || g.energy > before.regions[worst].energy)) worst = g.id;
    ASSERT_GE(worst, 0);
    const auto& faces = before.regions[worst].faces;
    int best_face = faces[0];
    double max_error = 0;
    for (int f : faces) {
      if (error[f] / area[f] < error[best_face] / area[best_face]) best_face = f;
      max_error = std::max(max_error, error[f]);
    }
    int w = -1;
    for (int f : faces)
      if (error[f] >= max_error * (1 - 1e-6) &&
          (w < 0 || (centre[f] - centre[best_face]).squaredNorm() > (centre[w] - centre[best_face]).squaredNorm()))
        w = f;
    ASSERT_GT(error[w], 1e-6);
    const Vector3d side = (m.positions[m.triangles[w][1]] - m.positions[m.triangles[w][0]])
                              .cross(m.positions[m.triangles[w][2]] - m.positions[m.triangles[w][0]])
                              .normalized();
    SCOPED_TRACE(testing::Message() << "seed " << seed << " worst region " << worst << " worst face " << w);

    ASSERT_TRUE(vsa.teleport()) << "a teleport from " << vsa.energy() << " was rejected";
    const Result after = vsa.result();
    expect_partition_invariants(m, after, o);
    EXPECT_LT(after.energy, before.energy);
    // w's region now is its whole side, fitted exactly: a new region (no
    // region of before had these faces), grown from a seed at w.
    const Region& g = after.regions[after.labels[w]];
    std::vector<int> side_faces;
    for (std::size_t f = 0; f < m.num_faces(); ++f) {
      const auto& t = m.triangles[f];
      const Vector3d n = (m.positions[t[1]] - m.positions[t[0]]).cross(m.positions[t[2]] - m.positions[t[0]]);
      if (n.normalized().dot(side) > 1 - 1e-9) side_faces.push_back(int(f));
    }
    EXPECT_EQ(g.faces, side_faces);
    EXPECT_NEAR(g.energy, 0.0, 1e-12);
    for (const Region& old : before.regions) EXPECT_NE(old.faces, g.faces) << "region " << old.id;
  }
  EXPECT_EQ(tried, 3) << "seedings that leave a cube side without a proxy";
}

// Engine::converge_below, the re-convergence that judges a teleport: on a
// random seeding that Lloyd still has far to take (the rounded box, no
// relaxation), an energy below zero is out of reach and the run is cut short
// (fewer steps than a full converge, which goes on while it gains); its
// energy is the lowest it saw. Against a bound it cannot miss (infinity) it
// runs as converge does, to the same partition.
TEST(Partition, ConvergeBelowStopsEarlyOnlyWhenTheBoundIsOutOfReach) {
  const Mesh m = test::rounded_box(2.0, 1.5, 1.0, 0.25).mesh;
  Options o;
  o.proxies = 12;
  o.seeding = Seeding::Random;
  o.relaxations = 0;
  o.primitives = Primitives::only({ProxyType::Plane});
  constexpr int kIterations = 12;
  int cut = 0;
  for (std::uint64_t seed = 0; seed < 4; ++seed) {
    o.seed = seed;
    detail::Engine start;
    detail::initialize(start.s, m, o);
    detail::seed_random(start.s);
    start.step();

    detail::Engine full = start;
    full.converge(kIterations, false);
    const int full_steps = full.s.iterations - start.s.iterations;

    detail::Engine unbounded = start;
    EXPECT_TRUE(unbounded.converge_below(kIterations, std::numeric_limits<double>::infinity()));
    EXPECT_EQ(unbounded.s.label, full.s.label) << "seed " << seed;
    EXPECT_EQ(unbounded.s.energy, full.s.energy) << "seed " << seed;

    detail::Engine hopeless = start;
    EXPECT_FALSE(hopeless.converge_below(kIterations, -1.0));
    const int steps = hopeless.s.iterations - start.s.iterations;
    EXPECT_LE(steps, full_steps) << "seed " << seed;
    cut += steps < full_steps;
    // The partition kept is the best of those it stepped through.
    EXPECT_LE(hopeless.s.energy, start.s.energy) << "seed " << seed;
    expect_partition_invariants(m, detail::make_result(hopeless), o);
  }
  EXPECT_GT(cut, 0) << "no hopeless re-convergence was cut short";
}
