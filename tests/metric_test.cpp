// The L2 closed form (eq. 1) against quadrature, and L2,1 (eq. 2).
#include <gtest/gtest.h>

#include <random>

#include "mesh/face_data.h"
#include "proxies/metric.h"

using namespace hvsa;
using Eigen::Vector3d;

namespace {
// ∫_T d(x)² dA by the centroid rule on an n×n regular subdivision.
double quadrature_l2(const Plane& p, const Vector3d& a, const Vector3d& b, const Vector3d& c,
                     int n) {
  const double area = 0.5 * (b - a).cross(c - a).norm();
  const double w = area / (double(n) * n);
  double sum = 0;
  for (int i = 0; i < n; ++i)
    for (int j = 0; i + j < n; ++j) {
      const double cs[2][2] = {{i + 1.0 / 3, j + 1.0 / 3}, {i + 2.0 / 3, j + 2.0 / 3}};
      for (int up = 0; up < (i + j < n - 1 ? 2 : 1); ++up) {
        const Vector3d x = a + cs[up][0] / n * (b - a) + cs[up][1] / n * (c - a);
        const double d = p.normal.dot(x - p.point);
        sum += w * d * d;
      }
    }
  return sum;
}
}  // namespace

TEST(L2Metric, ClosedFormMatchesQuadratureIncludingStraddlingTriangles) {
  std::mt19937 rng(3);
  std::uniform_real_distribution<double> u(-1, 1);
  Plane p{Vector3d(0.1, -0.2, 0.05), Vector3d(0.3, 0.4, 0.866).normalized()};
  int straddling = 0;
  for (int trial = 0; trial < 40; ++trial) {
    const Vector3d a(u(rng), u(rng), u(rng)), b(u(rng), u(rng), u(rng)), c(u(rng), u(rng), u(rng));
    const double area = 0.5 * (b - a).cross(c - a).norm();
    const double da = signed_distance(p, a), db = signed_distance(p, b), dc = signed_distance(p, c);
    if (std::min({da, db, dc}) < 0 && std::max({da, db, dc}) > 0) ++straddling;
    const double exact = l2_error(p, a, b, c, area);
    const double quad = quadrature_l2(p, a, b, c, 300);
    EXPECT_NEAR(exact, quad, 1e-4 * quad + 1e-12) << "trial " << trial;
  }
  EXPECT_GE(straddling, 10) << "the sample must contain triangles that straddle the plane";
}

TEST(L2Metric, UnsignedDistancesWouldOverestimateAStraddlingTriangle) {
  // The pitfall of a reference implementation: |d_i| instead of d_i.
  const Plane p{Vector3d::Zero(), Vector3d::UnitZ()};
  const Vector3d a(0, 0, -1), b(1, 0, 1), c(0, 1, 1);
  const double area = 0.5 * (b - a).cross(c - a).norm();
  const double quad = quadrature_l2(p, a, b, c, 300);
  EXPECT_NEAR(l2_error(p, a, b, c, area), quad, 1e-4 * quad);
  EXPECT_GT(l2_error_from_distances(1, 1, 1, area), 1.5 * quad);
}

TEST(L21Metric, ZeroOnOwnFacesAndFourTimesAreaForOpposite) {
  const Plane p{Vector3d::Zero(), Vector3d(1, 1, 0).normalized()};
  EXPECT_DOUBLE_EQ(l21_error(p, p.normal, Vector3d(3, 4, 5), 2.5), 0.0);
  EXPECT_NEAR(l21_error(p, -p.normal, Vector3d::Zero(), 2.5), 4 * 2.5, 1e-12);
  // Perpendicular: ||n - N||² = 2.
  EXPECT_NEAR(l21_error(p, Vector3d::UnitZ(), Vector3d::Zero(), 1.0), 2.0, 1e-12);
}
