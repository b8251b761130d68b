// Cone fit against exact and noisy cone patches, and on the data a cone must
// not claim (planes, cylinders). Tolerances (issue 12): exact data within
// 1e-9 × the diagonal for lengths and 1e-9 rad for angles; 1 % normal noise
// (σ = 1 % of the smallest radius) within 2 % for radii and 1° for angles.
#include <gtest/gtest.h>

#include <cmath>
#include <numeric>
#include <random>

#include "mesh/face_data.h"
#include "proxies/cone.h"
#include "proxies/metric.h"
#include "support/shapes.h"

using namespace hvsa;
using Eigen::Vector3d;

namespace {
constexpr double kDeg = 3.14159265358979323846 / 180;

// A patch of the nappe apex + t(cos θ a + sin θ r(φ)), t ∈ [t0, t1],
// φ ∈ [0, sweep], vertices exactly on the cone.
Mesh cone_patch(const Cone& c, double t0, double t1, double sweep, int around, int along) {
  const Vector3d e1 = c.axis.unitOrthogonal(), e2 = c.axis.cross(e1);
  Mesh m;
  for (int j = 0; j <= along; ++j)
    for (int i = 0; i <= around; ++i) {
      const double t = t0 + (t1 - t0) * j / along, phi = sweep * i / around;
      m.positions.push_back(c.apex + t * (std::cos(c.half_angle) * c.axis +
                                          std::sin(c.half_angle) * (std::cos(phi) * e1 + std::sin(phi) * e2)));
    }
  test::add_grid_triangles(m, 0, around, along);
  return m;
}

// Each vertex moved along the cone's normal by N(0, sigma²).
Mesh with_normal_noise(Mesh m, const Cone& c, double sigma, unsigned seed) {
  std::mt19937 rng(seed);
  std::normal_distribution<double> n(0, sigma);
  for (auto& p : m.positions) p += n(rng) * normal_at(c, p);
  return m;
}

std::vector<int> all(const Mesh& m) {
  std::vector<int> ids(m.num_faces());
  std::iota(ids.begin(), ids.end(), 0);
  return ids;
}

double diagonal(const Mesh& m) {
  Eigen::AlignedBox3d box;
  for (const auto& p : m.positions) box.extend(p);
  return box.diagonal().norm();
}

// The fit in input coordinates (FaceData works in a centred frame).
std::optional<Cone> cone_of(const Mesh& m, const FitOptions& o = {}) {
  const FaceData d = compute_face_data(m);
  auto c = fit_cone(d, all(m), o);
  if (c) c->apex += d.origin;
  return c;
}

double angle_between(const Vector3d& a, const Vector3d& b) { return std::atan2(a.cross(b).norm(), a.dot(b)); }

void expect_exact(const Cone& got, const Cone& truth, double diag, const char* what) {
  EXPECT_LT((got.apex - truth.apex).norm(), 1e-9 * diag) << what;
  EXPECT_LT(angle_between(got.axis, truth.axis), 1e-9) << what;
  EXPECT_NEAR(got.half_angle, truth.half_angle, 1e-9) << what;
}

const Eigen::Matrix3d kRotation = Eigen::AngleAxisd(0.7, Vector3d(1, 2, -0.5).normalized()).toRotationMatrix();
}  // namespace

TEST(ConeFit, ExactChamfersAndCountersinksWithinOneInABillion) {
  // Half-angles of chamfers of 20-70° and of countersinks of 82° and 90° (full angle).
  for (double deg : {20.0, 30.0, 41.0, 45.0, 60.0, 70.0}) {
    const Cone truth{Vector3d(0.3, -1.2, 2.0), (kRotation * Vector3d(0, 0, 1)).normalized(), deg * kDeg};
    // A band like a chamfer: the full turn, a short stretch of generator.
    const Mesh m = cone_patch(truth, 1.0, 1.3, 2 * M_PI * 0.999, 48, 4);
    const auto c = cone_of(m);
    ASSERT_TRUE(c) << deg;
    expect_exact(*c, truth, diagonal(m), std::to_string(deg).c_str());
  }
}

TEST(ConeFit, ExactQuarterSectorWithinOneInABillion) {
  const Cone truth{Vector3d(2, 1, -1), (kRotation * Vector3d(1, 0, 0)).normalized(), 35 * kDeg};
  const Mesh m = cone_patch(truth, 0.5, 2.0, M_PI / 2, 16, 10);
  const auto c = cone_of(m);
  ASSERT_TRUE(c);
  expect_exact(*c, truth, diagonal(m), "quarter");
}

TEST(ConeFit, SmallConeFarFromTheOrigin) {
  const Cone truth{Vector3d(1e3, -2e3, 5e2), Vector3d(0, 1, 1).normalized(), 50 * kDeg};
  const Mesh m = cone_patch(truth, 0.01, 0.02, 2 * M_PI * 0.99, 40, 5);
  const auto c = cone_of(m);
  ASSERT_TRUE(c);
  // Coordinates of 1e3 carry ~1e-13 of absolute rounding: 1e-9 of the 0.03 diagonal still holds.
  expect_exact(*c, truth, diagonal(m), "far");
}

TEST(ConeFit, OnePercentNormalNoise) {
  const Cone truth{Vector3d(0, 0, 0), Vector3d::UnitZ(), 45 * kDeg};
  // Smallest radius of the band: 1·sin 45°; σ = 1 % of it.
  const double sigma = 0.01 * std::sin(truth.half_angle);
  const Mesh m = with_normal_noise(cone_patch(truth, 1.0, 2.0, 2 * M_PI * 0.999, 60, 12), truth, sigma, 7);
  const auto c = cone_of(m);
  ASSERT_TRUE(c);
  EXPECT_LT(angle_between(c->axis, truth.axis), 1 * kDeg);
  EXPECT_LT(std::abs(c->half_angle - truth.half_angle), 1 * kDeg);
  EXPECT_LT((c->apex - truth.apex).norm(), 0.02);  // 2 % of the smallest radius' scale (1)
}

TEST(ConeFit, AxisPointsIntoTheNappeOfTheFaces) {
  // The same band with the faces on the other nappe of the double cone.
  const Cone up{Vector3d(0, 0, 0), Vector3d::UnitZ(), 30 * kDeg};
  const Cone down{Vector3d(0, 0, 0), -Vector3d::UnitZ(), 30 * kDeg};
  for (const Cone& truth : {up, down}) {
    const auto c = cone_of(cone_patch(truth, 1.0, 1.5, 2 * M_PI * 0.999, 32, 3));
    ASSERT_TRUE(c);
    EXPECT_GT(c->axis.dot(truth.axis), 1 - 1e-9);
  }
}

TEST(ConeFit, RefinementFromAPerturbedStartReachesTheTruth) {
  const Cone truth{Vector3d(0.1, 0.2, 0.3), Vector3d(1, 1, 0).normalized(), 55 * kDeg};
  const Mesh m = cone_patch(truth, 0.8, 1.6, 3.0, 30, 8);
  const FaceData d = compute_face_data(m);
  Cone start = truth;
  start.apex += Vector3d(0.05, -0.03, 0.02) - d.origin;
  start.axis = (Eigen::AngleAxisd(3 * kDeg, truth.axis.unitOrthogonal()) * truth.axis).normalized();
  start.half_angle += 2 * kDeg;
  Cone got = detail::refine_cone(d, all(m), start, {});
  const double before = l2_energy(d, all(m), start), after = l2_energy(d, all(m), got);
  EXPECT_LT(after, before);
  got.apex += d.origin;
  expect_exact(got, truth, diagonal(m), "refined");
}

TEST(ConeFit, RefinementIsNeverWorseOnNoisyData) {
  const Cone truth{Vector3d(0, 0, 0), Vector3d::UnitY(), 25 * kDeg};
  const Mesh m = with_normal_noise(cone_patch(truth, 1, 3, 2.0, 20, 10), truth, 0.02, 3);
  const FaceData d = compute_face_data(m);
  FitOptions unrefined;
  unrefined.refine = false;
  const auto a = fit_cone(d, all(m), unrefined);
  ASSERT_TRUE(a);
  const Cone b = detail::refine_cone(d, all(m), *a, {});
  EXPECT_LE(l2_energy(d, all(m), b), l2_energy(d, all(m), *a));
  // fit with refinement = refinement of the unrefined fit.
  const auto c = fit_cone(d, all(m), {});
  ASSERT_TRUE(c);
  EXPECT_EQ(c->apex, b.apex);
  EXPECT_EQ(c->half_angle, b.half_angle);
}

TEST(ConeFit, PlanesAndCylindersAreNotCones) {
  EXPECT_FALSE(cone_of(test::plane_grid(6, Vector3d(0, 0, 0), Vector3d(1, 0, 0), Vector3d(0, 1, 0))));
  EXPECT_FALSE(cone_of(test::transformed(test::cylinder_strip(1.0, 5.0, 3.0, 30, 8), kRotation, 2.0,
                                         Vector3d(1, 2, 3))));
  // A cone flatter than 89° is a plane.
  EXPECT_FALSE(cone_of(cone_patch({Vector3d::Zero(), Vector3d::UnitZ(), 89.5 * kDeg}, 1, 2, 6.2, 40, 4)));
}

TEST(ConeFit, DegenerateInputGivesNothingOrAValidCone) {
  // Fewer than 18 faces with area (three per parameter): an exact cone patch
  // of 16 faces gives none, of 18 the cone.
  const Cone exact{Vector3d::Zero(), Vector3d::UnitZ(), 0.5};
  EXPECT_FALSE(cone_of(cone_patch(exact, 1, 2, 1.0, 8, 1)));
  EXPECT_TRUE(cone_of(cone_patch(exact, 1, 2, 1.0, 9, 1)));
  // A sphere cap: any answer must be a valid cone, never NaN.
  if (const auto c = cone_of(test::sphere_cap(Vector3d(1, 2, 3), 2.0, 1.0, 8, 16))) {
    EXPECT_TRUE(is_valid(*c));
  }
  // Zero-area faces only.
  Mesh flat;
  flat.positions = {Vector3d(0, 0, 0), Vector3d(1, 0, 0), Vector3d(2, 0, 0)};
  for (int i = 0; i < 8; ++i) flat.triangles.push_back({0, 1, 2});
  EXPECT_FALSE(cone_of(flat));
}

TEST(ConeGeometry, DistanceNormalAndProjectionAreExact) {
  const Cone c{Vector3d(1, 2, 3), Vector3d(0, 0, 1), 30 * kDeg};
  const double s = std::sin(c.half_angle), k = std::cos(c.half_angle);
  // On the surface, outside, inside, on the axis, and behind the apex.
  const Vector3d on = c.apex + 2.0 * Vector3d(s, 0, k);
  EXPECT_NEAR(signed_distance(c, on), 0.0, 1e-15);
  const Vector3d n(k, 0, -s);  // outward normal of that generator
  EXPECT_NEAR(signed_distance(c, on + 0.3 * n), 0.3, 1e-15);
  EXPECT_NEAR(signed_distance(c, on - 0.3 * n), -0.3, 1e-15);
  EXPECT_LT((normal_at(c, on + 0.3 * n) - n).norm(), 1e-15);
  EXPECT_LT((project(c, on + 0.3 * n) - on).norm(), 1e-14);
  // On the axis at height h: distance h sin θ, inside.
  EXPECT_NEAR(signed_distance(c, c.apex + Vector3d(0, 0, 2)), -2 * s, 1e-15);
  EXPECT_NEAR(std::abs(signed_distance(c, project(c, c.apex + Vector3d(0, 0, 2)))), 0.0, 1e-15);
  // Behind the apex (beyond the nappe's reach): the apex is nearest.
  const Vector3d behind = c.apex + Vector3d(0.1, 0, -1);
  EXPECT_NEAR(signed_distance(c, behind), (behind - c.apex).norm(), 1e-15);
  EXPECT_LT((project(c, behind) - c.apex).norm(), 1e-15);
  // Just outside the apex region: the generator's foot.
  const Vector3d beside = c.apex + 0.5 * n + 0.01 * Vector3d(s, 0, k);
  EXPECT_NEAR(signed_distance(c, beside), 0.5, 1e-15);
  EXPECT_NEAR(signed_distance(c, c.apex), 0.0, 0.0);
}
