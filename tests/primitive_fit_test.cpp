// Sphere and cylinder fits (paper §3.1, §3.2) and the curvature tensor
// against analytic answers.
#include <gtest/gtest.h>

#include <numeric>

#include "mesh/curvature.h"
#include "mesh/face_data.h"
#include "proxies/sphere.h"
#include "proxies/cylinder.h"
#include "proxies/metric.h"
#include "support/shapes.h"

using namespace hvsa;
using Eigen::Vector3d;

namespace {
std::vector<int> all(const Mesh& m) {
  std::vector<int> ids(m.num_faces());
  std::iota(ids.begin(), ids.end(), 0);
  return ids;
}
std::vector<Vector3d> least_dirs(const Mesh& m) {
  std::vector<Vector3d> out;
  for (const auto& c : curvature_tensor(m, 2)) out.push_back(c.valid ? c.dir_least : Vector3d::Zero());
  return out;
}
// Sphere fit in input coordinates (FaceData works in a centred frame).
std::optional<Sphere> sphere_of(const Mesh& m) {
  const FaceData d = compute_face_data(m);
  auto s = fit_sphere(d, all(m));
  if (s) s->center += d.origin;
  return s;
}
std::optional<Cylinder> cylinder_of(const Mesh& m) {
  const FaceData d = compute_face_data(m);
  auto c = fit_cylinder(d, all(m), least_dirs(m));
  if (c) c->point += d.origin;
  return c;
}
double distance_to_line(const Vector3d& p, const Vector3d& a, const Vector3d& dir) {
  const Vector3d v = p - a;
  return (v - dir * dir.dot(v)).norm();
}
const Eigen::Matrix3d kRotation =
    Eigen::AngleAxisd(0.7, Vector3d(1, 2, -0.5).normalized()).toRotationMatrix();
}  // namespace

TEST(SphereFit, ExactCapWithinOneInABillion) {
  const Vector3d c(3, -1, 2);
  const auto s = sphere_of(test::sphere_cap(c, 2.5, 0.9, 12, 24));
  ASSERT_TRUE(s);
  EXPECT_NEAR(s->radius, 2.5, 1e-9 * 2.5);
  EXPECT_LT((s->center - c).norm(), 1e-9 * 2.5);
}

TEST(SphereFit, SmallCapFarFromOrigin) {
  // A 20° cap of radius 0.01 at 1e4 from the origin: centring and scaling
  // keep the Pratt system well conditioned.
  const Vector3d c(1e4, 2e4, -1e4);
  const auto s = sphere_of(test::sphere_cap(c, 0.01, 0.35, 8, 16));
  ASSERT_TRUE(s);
  EXPECT_NEAR(s->radius, 0.01, 1e-7 * 0.01);
  EXPECT_LT((s->center - c).norm(), 1e-7 * 0.01);
}

TEST(SphereFit, OnePercentNoise) {
  const Vector3d c(0, 0, 0);
  const auto s = sphere_of(test::with_noise(test::sphere_cap(c, 1.0, 1.2, 20, 40), 0.01, 11));
  ASSERT_TRUE(s);
  EXPECT_NEAR(s->radius, 1.0, 0.01);     // within 1 % of r
  EXPECT_LT((s->center - c).norm(), 0.01);
}

TEST(SphereFit, InvariantUnderRigidMotionAndScaling) {
  const Mesh m = test::with_noise(test::sphere_cap(Vector3d(0.2, 0.1, 0), 1.0, 1.0, 10, 20), 0.005, 3);
  const auto a = sphere_of(m);
  const Vector3d t(5, -7, 3);
  const double scale = 3.7;
  const auto b = sphere_of(test::transformed(m, kRotation, scale, t));
  ASSERT_TRUE(a && b);
  EXPECT_NEAR(b->radius, scale * a->radius, 1e-8 * b->radius);
  EXPECT_LT((b->center - (scale * (kRotation * a->center) + t)).norm(), 1e-8 * b->radius);
}

TEST(SphereFit, PlanarPatchGivesNone) {
  EXPECT_FALSE(sphere_of(test::plane_grid(6, Vector3d(0, 0, 0), Vector3d(1, 0, 0), Vector3d(0, 1, 0))));
  // Tilted and far away too.
  EXPECT_FALSE(sphere_of(test::transformed(
      test::plane_grid(6, Vector3d(0, 0, 0), Vector3d(1, 0, 0), Vector3d(0, 1, 0)), kRotation, 10,
      Vector3d(1e5, 0, 0))));
}

TEST(CylinderFit, ExactStripWithinOneInABillion) {
  for (double angle : {0.8, 2.0, 5.0}) {
    const Mesh m = test::transformed(test::cylinder_strip(1.5, angle, 4.0, 24, 10), kRotation, 1.0,
                                     Vector3d(1, 2, 3));
    const auto c = cylinder_of(m);
    ASSERT_TRUE(c) << angle;
    const Vector3d axis = kRotation * Vector3d::UnitZ();
    EXPECT_NEAR(std::abs(c->axis.dot(axis)), 1.0, 1e-9) << angle;
    EXPECT_NEAR(c->radius, 1.5, 1e-9 * 1.5) << angle;
    EXPECT_LT(distance_to_line(c->point, Vector3d(1, 2, 3), axis), 1e-9) << angle;
  }
}

TEST(CylinderFit, OnePercentNoise) {
  const Mesh m = test::with_noise(test::cylinder_strip(1.0, 3.0, 3.0, 30, 20), 0.01, 5);
  const auto c = cylinder_of(m);
  ASSERT_TRUE(c);
  EXPECT_GT(std::abs(c->axis.z()), std::cos(0.02));  // axis within 0.02 rad
  EXPECT_NEAR(c->radius, 1.0, 0.02);
  EXPECT_LT(distance_to_line(c->point, Vector3d::Zero(), Vector3d::UnitZ()), 0.02);
}

TEST(CylinderFit, InvariantUnderRigidMotionAndScaling) {
  const Mesh m = test::with_noise(test::cylinder_strip(1.0, 2.5, 2.0, 20, 10), 0.005, 9);
  const auto a = cylinder_of(m);
  const Vector3d t(-4, 2, 8);
  const double scale = 0.3;
  const auto b = cylinder_of(test::transformed(m, kRotation, scale, t));
  ASSERT_TRUE(a && b);
  EXPECT_NEAR(b->radius, scale * a->radius, 1e-7 * b->radius);
  EXPECT_NEAR(std::abs(b->axis.dot(kRotation * a->axis)), 1.0, 1e-9);
  EXPECT_LT(distance_to_line(scale * (kRotation * a->point) + t, b->point, b->axis), 1e-7 * b->radius);
}

TEST(CylinderFit, PlanarPatchAndSphereGiveNoCylinder) {
  EXPECT_FALSE(cylinder_of(test::plane_grid(8, Vector3d(0, 0, 0), Vector3d(1, 0, 0), Vector3d(0, 1, 0))));
  // A sphere cap: a cylinder may fit, but worse than the sphere.
  const Mesh cap = test::sphere_cap(Vector3d::Zero(), 1.0, 1.0, 12, 24);
  const FaceData d = compute_face_data(cap);
  const auto s = fit_sphere(d, all(cap));
  const auto c = fit_cylinder(d, all(cap), least_dirs(cap));
  ASSERT_TRUE(s);
  if (c) {
    EXPECT_GT(l2_energy(d, all(cap), *c), 100 * l2_energy(d, all(cap), *s) + 1e-12);
  }
}

TEST(CurvatureTensor, SphereCylinderSaddle) {
  {
    const auto k = curvature_tensor(test::sphere_cap(Vector3d::Zero(), 2.0, 1.2, 30, 60), 2);
    // Interior vertices (away from the cap's rim).
    for (int v = 0; v < 400; ++v) {
      ASSERT_TRUE(k[v].valid);
      EXPECT_NEAR(k[v].k_min, 0.5, 0.05) << v;
      EXPECT_NEAR(k[v].k_max, 0.5, 0.05) << v;
    }
  }
  {
    const Mesh m = test::cylinder_strip(2.0, 3.0, 6.0, 40, 30);
    const auto k = curvature_tensor(m, 2);
    for (int j = 5; j < 25; ++j)
      for (int i = 5; i < 35; ++i) {
        const auto& c = k[j * 41 + i];
        EXPECT_NEAR(c.k_max, 0.5, 0.05);
        EXPECT_NEAR(c.k_min, 0.0, 0.05);
        EXPECT_GT(std::abs(c.dir_least.z()), 0.99) << "least curvature along the axis";
        EXPECT_LT(std::abs(c.dir_max.z()), 0.1);
      }
  }
  {
    // z = (x² − y²)/2 with normal +z: principal curvatures ±1 at the origin.
    // Positive means convex (bending away from the normal), so along y.
    const Mesh m = test::height_field(40, 0.2, [](double x, double y) { return 0.5 * (x * x - y * y); });
    const auto k = curvature_tensor(m, 2);
    const auto& c = k[20 * 41 + 20];
    EXPECT_NEAR(c.k_max, 1.0, 0.1);
    EXPECT_NEAR(c.k_min, -1.0, 0.1);
    EXPECT_GT(std::abs(c.dir_max.y()), 0.99);
    EXPECT_GT(std::abs(c.dir_min.x()), 0.99);
  }
}
