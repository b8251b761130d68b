// B-spline machinery and the rolling-ball blend fit (paper §3.3).
#include <gtest/gtest.h>

#include <cmath>
#include <numeric>
#include <random>

#include "detail/bspline.h"
#include "hvsa/face_data.h"
#include "hvsa/fit.h"
#include "support/shapes.h"

using namespace hvsa;
using Eigen::Vector3d;

namespace {
// A 90° fillet of radius r swept by a ball whose centre runs along the
// parabola c(s) = (s, a s², 0), s in [-1, 1]: the surface points
// c + r (cos φ N + sin φ B), N the in-plane normal, B = z.
Mesh parabola_fillet(double a, double r, int along, int around) {
  Mesh m;
  for (int j = 0; j <= along; ++j) {
    const double s = -1 + 2.0 * j / along;
    const Vector3d c(s, a * s * s, 0), T = Vector3d(1, 2 * a * s, 0).normalized();
    const Vector3d N(-T.y(), T.x(), 0), B(0, 0, 1);
    for (int i = 0; i <= around; ++i) {
      const double ph = 0.5 * M_PI * i / around;
      m.positions.push_back(c + r * (std::cos(ph) * N + std::sin(ph) * B));
    }
  }
  test::add_grid_triangles(m, 0, around, along);
  return m;
}
std::vector<int> all(const Mesh& m) {
  std::vector<int> ids(m.num_faces());
  std::iota(ids.begin(), ids.end(), 0);
  return ids;
}
}  // namespace

TEST(BSpline, BasisIsAPartitionOfUnityAndInterpolatesEnds) {
  for (int n : {3, 4, 7, 15}) {
    std::vector<Vector3d> P(n);
    for (int i = 0; i < n; ++i) P[i] = Vector3d(i, (i * 7) % 3, 0.5 * i * i);
    for (double t = 0; t <= 1.0; t += 0.01) {
      double b[3];
      detail::quadratic_basis(n, t, b);
      EXPECT_NEAR(b[0] + b[1] + b[2], 1.0, 1e-14);
      EXPECT_GE(std::min({b[0], b[1], b[2]}), -1e-14);
    }
    EXPECT_LT((detail::curve_point(P, 0.0) - P.front()).norm(), 1e-14);
    EXPECT_LT((detail::curve_point(P, 1.0) - P.back()).norm(), 1e-14);
    // End tangents along the end legs of the control polygon.
    EXPECT_NEAR(detail::curve_derivative(P, 0.0).normalized().dot((P[1] - P[0]).normalized()), 1, 1e-12);
    // Derivative against central differences.
    for (double t : {0.13, 0.5, 0.77}) {
      const Vector3d fd = (detail::curve_point(P, t + 1e-6) - detail::curve_point(P, t - 1e-6)) / 2e-6;
      EXPECT_LT((fd - detail::curve_derivative(P, t)).norm(), 1e-5 * (1 + fd.norm()));
    }
  }
}

TEST(BSpline, ClosestPointMatchesDenseSampling) {
  const std::vector<Vector3d> P = {Vector3d(0, 0, 0), Vector3d(1, 2, 0), Vector3d(2, -1, 1),
                                   Vector3d(3, 1, 0), Vector3d(4, 0, 2)};
  std::mt19937 rng(1);
  std::uniform_real_distribution<double> u(-1, 5);
  for (int trial = 0; trial < 200; ++trial) {
    const Vector3d p(u(rng), u(rng) - 2, u(rng) - 2);
    double brute = INFINITY;
    for (int i = 0; i <= 20000; ++i) brute = std::min(brute, (detail::curve_point(P, i / 20000.0) - p).norm());
    // Rays beyond the ends.
    for (int e = 0; e < 2; ++e) {
      const Vector3d o = e ? P.back() : P.front(), d = e ? Vector3d(P[4] - P[3]) : Vector3d(P[0] - P[1]);
      const double s = std::max(0.0, (p - o).dot(d) / d.squaredNorm());
      brute = std::min(brute, (o + s * d - p).norm());
    }
    const auto c = detail::closest_on_extended_curve(P, p);
    EXPECT_LE(c.distance, brute + 1e-9);
    EXPECT_GT(c.distance, brute - 1e-3);  // sampling resolution
    EXPECT_NEAR((c.point - p).norm(), c.distance, 1e-12);
  }
}

TEST(BlendFit, RecoversAParabolaFillet) {
  const double r = 0.2;
  const Mesh m = parabola_fillet(0.3, r, 120, 12);
  const FaceData d = compute_face_data(m);
  const auto b = fit_blend(d, all(m));
  ASSERT_TRUE(b);
  EXPECT_NEAR(b->radius, r, 0.02 * r);
  // Every vertex within 2 % of r of the fitted blend surface.
  double worst = 0;
  for (const auto& p : d.positions) worst = std::max(worst, std::abs(signed_distance(*b, p)));
  EXPECT_LT(worst, 0.02 * r);
  // The centre trajectory follows the parabola (local frame: shift back).
  for (double t = 0.05; t < 0.96; t += 0.05) {
    const Vector3d c = detail::curve_point(b->control, t) + d.origin;
    EXPECT_NEAR(c.y(), 0.3 * c.x() * c.x(), 0.02 * r) << t;
    EXPECT_NEAR(c.z(), 0.0, 0.02 * r) << t;
  }
}

TEST(BlendFit, InconsistentRadiiAreRejected) {
  // A cone-like strip: the "ball" radius grows from 0.1 to 0.4 along it.
  Mesh m = parabola_fillet(0.0, 1.0, 120, 12);
  for (auto& p : m.positions) {
    const double s = p.x(), scale = 0.1 + 0.15 * (s + 1);
    p = Vector3d(s, 0, 0) + scale * Vector3d(0, p.y(), p.z());
  }
  const FaceData d = compute_face_data(m);
  EXPECT_FALSE(fit_blend(d, all(m)));
}

TEST(BlendFit, TooFewFacesGiveNone) {
  const Mesh m = parabola_fillet(0.3, 0.2, 3, 3);
  EXPECT_FALSE(fit_blend(compute_face_data(m), all(m)));
}
