// The hybrid engine on real meshes: with the right primitive per region the
// L2 energy falls below the planar engine's at the same k (paper §4).
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>

#include "hvsa/approximate.h"
#include "hvsa/io.h"
#include "support/meshes.h"
#include "support/partition_invariants.h"
#include "support/shapes.h"

using namespace hvsa;

namespace {

struct Case {
  const char* mesh;
  int k;
  bool shared_only;  // only in ../shared: skipped, saying so, when absent
  /// Required E(spheres+cylinders) / E(planes) at the end of those phases
  /// (L2): about 2.5x the ratio measured at a6f5732 (in the comment of each
  /// case; anchor_dense's 1e-4 is near the fits' floor, so 10x there).
  double phase1_ratio;
};

void expect_valid(const Result& r) {
  ASSERT_TRUE(std::isfinite(r.energy));
  for (const auto& g : r.regions) {
    EXPECT_TRUE(is_valid(g.proxy)) << "region " << g.id << " " << type_name(g.proxy);
    EXPECT_TRUE(std::isfinite(g.energy));
    std::visit(
        [&](const auto& p) {
          using T = std::decay_t<decltype(p)>;
          if constexpr (std::is_same_v<T, Cone>) {
            EXPECT_GE(p.half_angle, kMinConeHalfAngle);
            EXPECT_LE(p.half_angle, kMaxConeHalfAngle);
          } else if constexpr (std::is_same_v<T, Torus>) {
            EXPECT_GT(p.minor_radius, 0.0);
            EXPECT_GE(p.major_radius, 0.0);
          } else if constexpr (!std::is_same_v<T, Plane>) {
            EXPECT_GT(p.radius, 0.0);
            EXPECT_TRUE(std::isfinite(p.radius));
          }
        },
        g.proxy);
  }
}

class RealMeshHybrid : public ::testing::TestWithParam<Case> {};

TEST_P(RealMeshHybrid, L2EnergyBelowPlanarAtSameK) {
  const Case c = GetParam();
  const std::string path = test::find_mesh(c.mesh);
  if (path.empty()) {
    if (c.shared_only) GTEST_SKIP() << c.mesh << " is only in ../shared/data/meshes, not present here";
    FAIL() << c.mesh << " not found in " << test::mesh_search_path();
  }
  const Mesh m = read_mesh(path);
  Options planar;
  planar.proxies = c.k;
  planar.metric = Metric::L2;
  planar.primitives = hvsa::Primitives::only({hvsa::ProxyType::Plane});
  Options hybrid = planar;
  hybrid.primitives = hvsa::Primitives{};
  const Result p = approximate(m, planar), h = approximate(m, hybrid);
  expect_valid(h);
  test::expect_partition_invariants(m, h, hybrid);
  EXPECT_LT(h.partition_energy, p.partition_energy) << c.mesh << ": hybrid " << h.energy << " planar " << p.energy;
  // The progressive phases ran in order. The first allows planes only, so it
  // is exactly the planar engine's run (same seeding, deterministic); the
  // spheres and cylinders of the second lower the energy by a stated margin,
  // and the result uses them.
  ASSERT_EQ(h.phases.size(), 3u);  // cones and tori are opt-in
  EXPECT_EQ(h.phases[0].name, "planes");
  EXPECT_EQ(h.phases[1].name, "spheres+cylinders");
  EXPECT_EQ(h.phases[2].name, "blends");
  for (std::size_t i = 1; i < h.phases.size(); ++i)
    EXPECT_LE(h.phases[i].energy, h.phases[i - 1].energy) << "phase " << h.phases[i].name << " raised the energy";
  EXPECT_EQ(h.phases[0].energy, p.partition_energy) << "the planar phase is not the planar engine's run";
  EXPECT_LT(h.phases[1].energy, c.phase1_ratio * h.phases[0].energy)
      << c.mesh << ": spheres+cylinders " << h.phases[1].energy << " planes " << h.phases[0].energy
      << " (ratio " << h.phases[1].energy / h.phases[0].energy << ")";
  int curved = 0;
  for (const auto& g : h.regions) curved += type_of(g.proxy) != ProxyType::Plane;
  EXPECT_GE(curved, 1) << "every region is still a plane";
  // L2,1 too: the default metric.
  Options hybrid21 = hybrid;
  hybrid21.metric = Metric::L21;
  const Result h21 = approximate(m, hybrid21);
  expect_valid(h21);
  test::expect_partition_invariants(m, h21, hybrid21);
}

void PrintTo(const Case& c, std::ostream* os) { *os << c.mesh << " k " << c.k; }

INSTANTIATE_TEST_SUITE_P(Meshes, RealMeshHybrid,
                         ::testing::Values(Case{"fandisk.off", 24, false, 0.05},  // 0.0177
                                           Case{"mech-holes-shark.off", 30, false, 0.6},  // 0.253
                                           Case{"couplingdown.off", 30, false, 0.1},  // 0.0380
                                           Case{"anchor_dense.off", 30, false, 0.001},  // 0.000108
                                           Case{"rocker-arm.off", 30, true, 0.2},  // 0.0719
                                           Case{"bunny00.off", 31, false, 0.4}),  // 0.168
                         [](const auto& test_info) {
                           std::string n = test_info.param.mesh;
                           for (char& ch : n)
                             if (!std::isalnum(static_cast<unsigned char>(ch))) ch = '_';
                           return n + "_k" + std::to_string(test_info.param.k);
                         });

TEST(Hybrid, TheScaleOfTheInputDoesNotChangeThePartition) {
  // The fits' Levenberg–Marquardt damping had an absolute floor (1e-12)
  // that outweighed JᵀJ on small parts: fandisk scaled by 1e-6 gave 2944 of
  // 12946 labels other than at its own scale, and by 2⁻²⁰ 28 (tester). Every
  // threshold is relative to the data, so a scaled mesh gives the same
  // labels and types (exactly so for powers of two).
  const std::string path = test::find_mesh("fandisk.off");
  ASSERT_FALSE(path.empty()) << "fandisk.off not found in " << test::mesh_search_path();
  const Mesh mesh = read_mesh(path);
  Options o;
  o.proxies = 30;
  const Result base = approximate(mesh, o);
  for (double scale : {std::ldexp(1.0, -20), 1e-6, 1e6}) {
    SCOPED_TRACE(scale);
    Mesh scaled = mesh;
    for (auto& p : scaled.positions) p *= scale;
    const Result r = approximate(scaled, o);
    ASSERT_EQ(r.regions.size(), base.regions.size());
    std::size_t differ = 0;
    for (std::size_t f = 0; f < mesh.num_faces(); ++f) differ += r.labels[f] != base.labels[f];
    EXPECT_EQ(differ, 0u);
    for (std::size_t i = 0; i < r.regions.size(); ++i)
      EXPECT_EQ(type_of(r.regions[i].proxy), type_of(base.regions[i].proxy)) << "region " << i;
    // L2,1 energies are areas (normal deviations are scale-free): × scale².
    EXPECT_NEAR(r.partition_energy / (scale * scale), base.partition_energy, 1e-9 * base.partition_energy);
  }
}

TEST(Hybrid, SphereMeshBecomesOneSphere) {
  const std::string path = test::find_mesh("sphere.off");
  ASSERT_FALSE(path.empty()) << "sphere.off not found in " << test::mesh_search_path();
  const Mesh m = read_mesh(path);
  Options o;
  o.proxies = 1;
  const Result r = approximate(m, o);
  ASSERT_EQ(r.regions.size(), 1u);
  EXPECT_EQ(type_of(r.regions[0].proxy), ProxyType::Sphere);
}

TEST(Hybrid, FandiskTopFaceIsATorusWithEveryType) {
  // fandisk's broad top face is a narrow band of a torus (R = 2.607,
  // r = 0.1907 in the file's units, a twentieth of the turn; fitted to its
  // vertices alone, RMS 2.6e-5). A cylinder fits it to 2.4e-3, and so well
  // in normals that the torus fitted from the normal lines lost to it
  // unrefined and was never refined: the torus is grown from the refined
  // cylinder (ProxyTypeTraits::grow). With every type at k = 24 one region
  // is that torus, within 1 % in both radii.
  const std::string path = test::find_mesh("fandisk.off");
  ASSERT_FALSE(path.empty()) << "fandisk.off not found in " << test::mesh_search_path();
  const Mesh m = read_mesh(path);
  Options o;
  o.proxies = 24;
  o.primitives = hvsa::Primitives::all();
  const Result r = approximate(m, o);
  int found = 0;
  for (const auto& region : r.regions)
    if (const auto* t = std::get_if<Torus>(&region.proxy))
      if (std::abs(t->major_radius - 2.607) < 0.01 * 2.607 && std::abs(t->minor_radius - 0.1907) < 0.01 * 0.1907) {
        ++found;
        std::printf("[ figures  ] region %d: torus R %.4f r %.4f, %zu faces\n", region.id, t->major_radius,
                    t->minor_radius, region.faces.size());
      }
  EXPECT_GE(found, 1);
}

TEST(Hybrid, CylinderStripWithPlanesOff) {
  // Only cylinders allowed after the planar phase: a cylinder strip is one.
  const Mesh m = test::cylinder_strip(1.0, 3.0, 2.0, 30, 10);
  Options o;
  o.proxies = 1;
  o.primitives = hvsa::Primitives::only({hvsa::ProxyType::Cylinder});
  const Result r = approximate(m, o);
  ASSERT_EQ(type_of(r.regions[0].proxy), ProxyType::Cylinder);
  EXPECT_NEAR(std::get<Cylinder>(r.regions[0].proxy).radius, 1.0, 1e-6);
}

TEST(Hybrid, ExactSphereCapTakesTheRadiusOfItsDistanceFit) {
  // A cap's vertices on the sphere: the L2,1 energy of a sphere does not
  // depend on its radius (its normals point away from the centre whatever
  // the radius), so the radius is the refinement by distance's, exact;
  // the fit from the face barycentres alone, inside the sphere, is off by
  // about 1e-3 of it.
  const Eigen::Vector3d centre(0.5, -1.0, 2.0);
  const Mesh m = test::sphere_cap(centre, 1.5, 1.2, 12, 36);
  Options o;
  o.proxies = 1;
  o.primitives = hvsa::Primitives::only({hvsa::ProxyType::Sphere});
  const Result r = approximate(m, o);
  ASSERT_EQ(type_of(r.regions[0].proxy), ProxyType::Sphere);
  const Sphere& s = std::get<Sphere>(r.regions[0].proxy);
  EXPECT_NEAR(s.radius, 1.5, 1.5e-9);
  EXPECT_LT((s.center - centre).norm(), 1.5e-9);
}

// A band bent about a distant axis (a torus band), with the default types,
// which have no torus: one region, delivered as a blend within 1e-3 r RMS of
// the vertices (measured 3.8e-5 r under both metrics); a cylinder, the best
// of the default types without blends, is off by more than 0.1 r.
TEST(Hybrid, BandBentAboutADistantAxisIsABlendWithTheDefaultTypes) {
  const double r = 0.19;
  const double arc = 25 * M_PI / 180, band = M_PI / 3;  // half-angles around the axis and the tube
  const Mesh m = test::torus_patch(Torus{Eigen::Vector3d::Zero(), Eigen::Vector3d::UnitZ(), 2.6, r}, -arc, arc, 60, -band, band, 12);
  auto rms = [&](const Result& res) {
    double sum = 0;
    for (const auto& p : m.positions) sum += std::pow(signed_distance(res.regions[0].proxy, p), 2);
    return std::sqrt(sum / m.positions.size());
  };
  for (Metric metric : {Metric::L21, Metric::L2}) {
    SCOPED_TRACE(metric == Metric::L21 ? "L2,1" : "L2");
    Options o;
    o.proxies = 1;
    o.metric = metric;
    const Result blend = approximate(m, o);
    ASSERT_EQ(type_of(blend.regions[0].proxy), ProxyType::Blend);
    EXPECT_LT(rms(blend), 1e-3 * r);
    o.primitives = hvsa::Primitives::only({hvsa::ProxyType::Cylinder});
    const Result cylinder = approximate(m, o);
    ASSERT_EQ(type_of(cylinder.regions[0].proxy), ProxyType::Cylinder);
    EXPECT_GT(rms(cylinder), 0.1 * r);
  }
}

}  // namespace
