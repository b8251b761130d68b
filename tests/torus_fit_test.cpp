// Torus fit against analytic answers: grids in the torus's angles (u around
// the axis, v around the tube), vertices exactly on the surface unless noise
// is asked for (along the normal). Each test prints its measured errors.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <numeric>
#include <random>

#include "mesh/face_data.h"
#include "proxies/metric.h"
#include "proxies/cylinder.h"
#include "proxies/torus.h"
#include "support/shapes.h"

using namespace hvsa;
using Eigen::Vector3d;

namespace {

constexpr double kPi = 3.14159265358979323846;

std::vector<int> all(const Mesh& m) {
  std::vector<int> ids(m.num_faces());
  std::iota(ids.begin(), ids.end(), 0);
  return ids;
}

// Fit in input coordinates (FaceData works in a centred frame).
std::optional<Torus> torus_of(const Mesh& m, const FitOptions& options = {}) {
  const FaceData d = compute_face_data(m);
  auto t = fit_torus(d, all(m), options);
  if (t) t->center += d.origin;
  return t;
}

double angle_between_lines(const Vector3d& a, const Vector3d& b) {
  return std::atan2(a.cross(b).norm(), std::abs(a.dot(b)));  // accurate near 0, unlike acos
}

struct Errors {
  double center, axis, major, minor;  // absolute: lengths and radians
};

Errors errors(const Torus& fit, const Torus& truth) {
  return {(fit.center - truth.center).norm(), angle_between_lines(fit.axis, truth.axis),
          std::abs(fit.major_radius - truth.major_radius), std::abs(fit.minor_radius - truth.minor_radius)};
}

void print(const char* what, const Errors& e, double diag) {
  std::printf("[%s] centre %.2e diag, axis %.2e rad, R %.2e diag, r %.2e diag\n", what, e.center / diag,
              e.axis, e.major / diag, e.minor / diag);
}

// The exact-data tolerances: 1e-9 × the diagonal for lengths, 1e-9 rad for angles.
void expect_exact(const Torus& fit, const Torus& truth, double diag, const char* what) {
  const Errors e = errors(fit, truth);
  print(what, e, diag);
  EXPECT_TRUE(is_valid(fit));
  EXPECT_LT(e.center, 1e-9 * diag) << what;
  EXPECT_LT(e.axis, 1e-9) << what;
  EXPECT_LT(e.major, 1e-9 * diag) << what;
  EXPECT_LT(e.minor, 1e-9 * diag) << what;
}

const Eigen::Matrix3d kRotation =
    Eigen::AngleAxisd(0.7, Vector3d(1, 2, -0.5).normalized()).toRotationMatrix();
// R = 2.5, r = 0.8 about a tilted axis, off the origin.
const Torus kTruth{Vector3d(1.3, -0.7, 2.1), kRotation * Vector3d::UnitZ(), 2.5, 0.8};
// The quarter of the tube a concave fillet between a plate (below the
// torus's plane) and a boss (inside the ring) uses: nearest the axis, below
// the centre, where the Gaussian curvature is negative.
constexpr double kFilletV0 = kPi, kFilletV1 = 1.5 * kPi;

}  // namespace

TEST(TorusFit, FullTorusExactRecoversCentreAxisAndRadii) {
  const Mesh m = test::torus_patch(kTruth, 0, 2 * kPi, 48, 0, 2 * kPi, 24);
  const auto t = torus_of(m);
  ASSERT_TRUE(t);
  expect_exact(*t, kTruth, bounding_box_diagonal(m), "full torus");
}

TEST(TorusFit, FilletBandFullTurnExactRecoversTorus) {
  // The concave fillet quarter, and the convex one (a rounded outer edge).
  for (double v0 : {kFilletV0, 0.0}) {
    const Mesh m = test::torus_patch(kTruth, 0, 2 * kPi, 64, v0, v0 + 0.5 * kPi, 6);
    const auto t = torus_of(m);
    ASSERT_TRUE(t) << v0;
    expect_exact(*t, kTruth, bounding_box_diagonal(m), v0 > 0 ? "fillet 360x90 concave" : "fillet 360x90 convex");
  }
}

TEST(TorusFit, FilletBandQuarterTurnExactRecoversTorus) {
  const Mesh m = test::torus_patch(kTruth, 0.3, 0.3 + 0.5 * kPi, 16, kFilletV0, kFilletV1, 6);
  const auto t = torus_of(m);
  ASSERT_TRUE(t);
  expect_exact(*t, kTruth, bounding_box_diagonal(m), "fillet 90x90");
}

TEST(TorusFit, OnePercentNormalNoiseRadiiWithinTwoPercentAxisWithinOneDegree) {
  const Torus truth{Vector3d(-0.4, 0.9, 0.2), kRotation * Vector3d(1, 0, 0), 3.0, 1.0};
  const Mesh m = test::torus_patch(truth, 0, 2 * kPi, 60, 0, 2 * kPi, 24, 0.01 * truth.minor_radius, 7);
  const auto t = torus_of(m);
  ASSERT_TRUE(t);
  const Errors e = errors(*t, truth);
  std::printf("[noisy ring R=3r] centre %.2e r, axis %.2e deg, R %.2e rel, r %.2e rel\n",
              e.center / truth.minor_radius, e.axis * 180 / kPi, e.major / truth.major_radius,
              e.minor / truth.minor_radius);
  EXPECT_LT(e.major, 0.02 * truth.major_radius);
  EXPECT_LT(e.minor, 0.02 * truth.minor_radius);
  EXPECT_LT(e.axis, kPi / 180);
  EXPECT_LT(e.center, 0.02 * truth.minor_radius);
}

TEST(TorusFit, NoisyFilletBandRadiiWithinTwoPercentAxisWithinOneDegree) {
  const Mesh m = test::torus_patch(kTruth, 0, 2 * kPi, 64, kFilletV0, kFilletV1, 8, 0.01 * kTruth.minor_radius, 3);
  const auto t = torus_of(m);
  ASSERT_TRUE(t);
  const Errors e = errors(*t, kTruth);
  std::printf("[noisy fillet 360x90] centre %.2e r, axis %.2e deg, R %.2e rel, r %.2e rel\n",
              e.center / kTruth.minor_radius, e.axis * 180 / kPi, e.major / kTruth.major_radius,
              e.minor / kTruth.minor_radius);
  EXPECT_LT(e.major, 0.02 * kTruth.major_radius);
  EXPECT_LT(e.minor, 0.02 * kTruth.minor_radius);
  EXPECT_LT(e.axis, kPi / 180);
}

TEST(TorusFit, SmallTorusFarFromOriginExact) {
  const Torus truth{Vector3d(1e3, -2e3, 5e2), kRotation * Vector3d(0, 1, 0), 0.02, 0.005};
  {
    const Mesh m = test::torus_patch(truth, 0, 2 * kPi, 48, 0, 2 * kPi, 24);
    const auto t = torus_of(m);
    ASSERT_TRUE(t);
    expect_exact(*t, truth, bounding_box_diagonal(m), "small far full");
  }
  {
    const Mesh m = test::torus_patch(truth, 0, 2 * kPi, 64, kFilletV0, kFilletV1, 6);
    const auto t = torus_of(m);
    ASSERT_TRUE(t);
    expect_exact(*t, truth, bounding_box_diagonal(m), "small far fillet 360x90");
  }
}

TEST(TorusFit, UnrefinedFitIsNearTheTruth) {
  // The start LM gets: wrong signs (h₀) or swapped radii would be far off.
  FitOptions unrefined;
  unrefined.refine = false;
  const struct {
    const char* what;
    Mesh mesh;
  } cases[] = {{"unrefined full", test::torus_patch(kTruth, 0, 2 * kPi, 96, 0, 2 * kPi, 48)},
               {"unrefined fillet 360x90", test::torus_patch(kTruth, 0, 2 * kPi, 96, kFilletV0, kFilletV1, 12)},
               {"unrefined fillet 90x90", test::torus_patch(kTruth, 0.3, 0.3 + 0.5 * kPi, 24, kFilletV0, kFilletV1, 12)}};
  for (const auto& c : cases) {
    const auto t = torus_of(c.mesh, unrefined);
    ASSERT_TRUE(t) << c.what;
    const Errors e = errors(*t, kTruth);
    print(c.what, e, bounding_box_diagonal(c.mesh));
    EXPECT_LT(e.center, 0.01 * kTruth.minor_radius) << c.what;
    EXPECT_LT(e.axis, kPi / 180) << c.what;
    EXPECT_LT(e.major, 0.01 * kTruth.minor_radius) << c.what;
    EXPECT_LT(e.minor, 0.01 * kTruth.minor_radius) << c.what;
  }
}

TEST(TorusFit, RefineFromPerturbedStartConvergesToTruth) {
  const Mesh m = test::torus_patch(kTruth, 0, 2 * kPi, 64, kFilletV0, kFilletV1, 6);
  const FaceData d = compute_face_data(m);
  const Vector3d tilt_axis = kTruth.axis.unitOrthogonal();
  const Torus start{kTruth.center - d.origin, Eigen::AngleAxisd(3 * kPi / 180, tilt_axis) * kTruth.axis,
                    1.05 * kTruth.major_radius, kTruth.minor_radius};
  auto t = detail::refine_torus(d, all(m), start, FitOptions{});
  ASSERT_TRUE(t);
  t->center += d.origin;
  expect_exact(*t, kTruth, bounding_box_diagonal(m), "refined from R+5%, 3 deg");
}

TEST(TorusFit, RefinementNeverRaisesTheEnergyAndEqualsFitWithRefine) {
  FitOptions unrefined;
  unrefined.refine = false;
  const Mesh meshes[] = {
      test::torus_patch(kTruth, 0, 2 * kPi, 48, 0, 2 * kPi, 24),
      test::torus_patch(kTruth, 0, 2 * kPi, 64, kFilletV0, kFilletV1, 8, 0.01 * kTruth.minor_radius, 5),
      test::torus_patch(kTruth, 0.3, 0.3 + 0.5 * kPi, 16, kFilletV0, kFilletV1, 6, 0.01 * kTruth.minor_radius, 9),
      test::sphere_cap(Vector3d(0.5, 0, 0), 1.0, 1.0, 12, 24)};
  for (const Mesh& m : meshes) {
    const FaceData d = compute_face_data(m);
    const auto ids = all(m);
    const auto start = fit_torus(d, ids, unrefined);
    if (!start) continue;  // the sphere cap may give none
    const auto refined = detail::refine_torus(d, ids, *start, FitOptions{});
    ASSERT_TRUE(refined);
    const double before = l2_energy(d, ids, *start), after = l2_energy(d, ids, *refined);
    std::printf("[energy] before %.3e after %.3e\n", before, after);
    EXPECT_LE(after, before);
    const auto direct = fit_torus(d, ids);
    ASSERT_TRUE(direct);
    EXPECT_EQ(direct->center, refined->center);
    EXPECT_EQ(direct->axis, refined->axis);
    EXPECT_EQ(direct->major_radius, refined->major_radius);
    EXPECT_EQ(direct->minor_radius, refined->minor_radius);
  }
}

TEST(TorusFit, PlaneGivesNone) {
  EXPECT_FALSE(torus_of(test::plane_grid(8, Vector3d(0, 0, 0), Vector3d(1, 0, 0), Vector3d(0, 1, 0))));
  EXPECT_FALSE(torus_of(test::transformed(
      test::plane_grid(8, Vector3d(0, 0, 0), Vector3d(1, 0, 0), Vector3d(0, 1, 0)), kRotation, 10,
      Vector3d(1e5, 0, 0))));
}

TEST(TorusFit, CylinderStripGivesNoneOrAValidTorus) {
  for (double angle : {0.8, 2.0, 5.0}) {
    const Mesh m = test::transformed(test::cylinder_strip(1.5, angle, 4.0, 24, 10), kRotation, 1.0,
                                     Vector3d(1, 2, 3));
    const auto t = torus_of(m);
    std::printf("[cylinder %.1f rad] %s\n", angle, t ? "torus" : "none");
    if (t) {
      EXPECT_TRUE(is_valid(*t)) << angle;
    }
  }
}

TEST(TorusFit, SphereCapGivesNoneOrAValidTorus) {
  const Mesh m = test::transformed(test::sphere_cap(Vector3d::Zero(), 1.0, 1.0, 12, 24), kRotation, 2.0,
                                   Vector3d(-3, 1, 4));
  const auto t = torus_of(m);
  if (t) {
    std::printf("[sphere cap r=2] R %.3e r %.6f\n", t->major_radius, t->minor_radius);
    EXPECT_TRUE(is_valid(*t));
  } else {
    std::printf("[sphere cap r=2] none\n");
  }
}

TEST(TorusFit, FewerThan21FacesWithAreaGiveNone) {
  // Three faces per parameter: 20 exact faces give none, 21 the torus.
  Mesh m = test::torus_patch(kTruth, 0, 0.6, 10, kFilletV0, kFilletV0 + 0.6, 1);
  ASSERT_EQ(m.num_faces(), 20u);
  EXPECT_FALSE(torus_of(m));
  m.triangles.push_back({0, 0, 1});  // a 21st face without area
  EXPECT_FALSE(torus_of(m));
  Mesh m21 = test::torus_patch(kTruth, 0, 0.6, 11, kFilletV0, kFilletV0 + 0.6, 1);
  m21.triangles.pop_back();
  ASSERT_EQ(m21.num_faces(), 21u);
  EXPECT_TRUE(torus_of(m21));
}

// fandisk's top face: a twentieth of the turn of a torus with R/r = 13.7,
// from the top of the tube to its outer equator, which a cylinder fits to
// 1 % of r. About the centre and R the refinement crawled (R 2.42 -> 2.97
// in 30 steps, the energy 1.6 times lower); about the band it converges.
const Torus kBigTorus{Vector3d(0.4, -2.9, 0.3), kRotation * Vector3d::UnitX(), 2.6, 0.19};

TEST(TorusFit, NarrowBandOfABigTorusExactRecoversTorus) {
  const Mesh m = test::torus_patch(kBigTorus, -0.05 * kPi, 0.05 * kPi, 40, 0, 0.5 * kPi, 20);
  const auto t = torus_of(m);
  ASSERT_TRUE(t);
  expect_exact(*t, kBigTorus, bounding_box_diagonal(m), "big torus, narrow band");
}

TEST(TorusFit, NarrowBandOfABigTorusGrowsFromItsCylinder) {
  const Mesh m = test::torus_patch(kBigTorus, -0.05 * kPi, 0.05 * kPi, 40, 0, 0.5 * kPi, 20);
  const FaceData d = compute_face_data(m);
  const auto cylinder = fit_cylinder(d, all(m), {}, {});
  ASSERT_TRUE(cylinder);
  const double cylinder_energy = l2_energy(d, all(m), *cylinder);
  auto t = detail::torus_from_cylinder(d, all(m), *cylinder, {});
  ASSERT_TRUE(t);
  const double torus_energy = l2_energy(d, all(m), *t);
  std::printf("[big torus from its cylinder] L2 energy cylinder %.3e, torus %.3e\n", cylinder_energy, torus_energy);
  t->center += d.origin;
  expect_exact(*t, kBigTorus, bounding_box_diagonal(m), "big torus grown from its cylinder");
}

TEST(TorusFit, ACylinderDoesNotGrowIntoATorus) {
  // An exact cylinder's best torus is the cylinder (curvature 0): none.
  const Mesh m = test::transformed(test::cylinder_strip(1.5, 2.0, 4.0, 24, 10), kRotation, 1.0, Vector3d(1, 2, 3));
  const FaceData d = compute_face_data(m);
  const auto cylinder = fit_cylinder(d, all(m), {}, {});
  ASSERT_TRUE(cylinder);
  // The cylinder fits exactly: no step bends it, and nothing comes back.
  EXPECT_FALSE(detail::torus_from_cylinder(d, all(m), *cylinder, {}));
}
