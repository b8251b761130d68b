// Plane fits against analytic answers (CSAD04; paper §2).
#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <numeric>
#include <random>

#include "mesh/face_data.h"
#include "proxies/plane.h"
#include "proxies/metric.h"
#include "support/shapes.h"

using namespace hvsa;
using Eigen::Vector3d;

namespace {
std::vector<int> all_faces(const FaceData& d) {
  std::vector<int> ids(d.size());
  std::iota(ids.begin(), ids.end(), 0);
  return ids;
}
double sum_l2(const FaceData& d, const Plane& p) {
  double e = 0;
  for (std::size_t f = 0; f < d.size(); ++f) {
    const auto& t = d.triangles[f];
    e += l2_error(p, d.positions[t[0]], d.positions[t[1]], d.positions[t[2]], d.area[f]);
  }
  return e;
}
}  // namespace

TEST(PlaneFit, RecoversTiltedPlaneFarFromOrigin) {
  const Vector3d n = Vector3d(1, -2, 0.5).normalized();
  const Vector3d u = n.unitOrthogonal() * 3.0, v = n.cross(u).normalized() * 2.0;
  const Vector3d origin(1e6, -2e6, 5e5);
  const Mesh m = test::plane_grid(8, origin, u, v);
  const FaceData d = compute_face_data(m);
  const PlaneMoments mom = plane_moments(d, all_faces(d));
  for (const Plane& p : {fit_plane_l2(mom), fit_plane_l21(mom)}) {
    // The fit is in the local frame of d; its normal is frame-independent.
    EXPECT_NEAR(std::abs(p.normal.dot(n)), 1.0, 1e-12);
    EXPECT_GT(p.normal.dot(d.normal[0]), 0.0) << "normal oriented like the faces";
    // Centroid of the grid: origin + (u+v)/2.
    EXPECT_LT((p.point + d.origin - (origin + 0.5 * (u + v))).norm(), 1e-6);
  }
  EXPECT_NEAR(plane_fit_energy_l2(mom), 0.0, 1e-9);
  EXPECT_NEAR(plane_fit_energy_l21(mom), 0.0, 1e-12);
}

TEST(PlaneFit, L2UsesExactTriangleCovarianceNotBarycentres) {
  // One triangle: the barycentre alone cannot give a plane, the exact
  // covariance does, and its smallest eigenvalue is 0.
  Mesh m;
  m.positions = {Vector3d(0, 0, 0), Vector3d(2, 0, 1), Vector3d(0, 3, 1)};
  m.triangles = {{0, 1, 2}};
  const FaceData d = compute_face_data(m);
  const Plane p = fit_plane_l2(plane_moments(d, all_faces(d)));
  EXPECT_NEAR(std::abs(p.normal.dot(d.normal[0])), 1.0, 1e-12);
  // Second moment against a direct quadrature of the triangle.
  const auto& P = d.positions;
  Eigen::Matrix3d q = Eigen::Matrix3d::Zero();
  const int n = 400;
  double area = 0;
  for (int i = 0; i < n; ++i)
    for (int j = 0; i + j < n; ++j)
      for (int up = 0; up < (i + j < n - 1 ? 2 : 1); ++up) {
        // Centroid rule on a regular subdivision.
        Vector3d b = up ? Vector3d(i + 2.0 / 3, j + 2.0 / 3, 0) : Vector3d(i + 1.0 / 3, j + 1.0 / 3, 0);
        b /= n;
        const Vector3d x = P[0] + b.x() * (P[1] - P[0]) + b.y() * (P[2] - P[0]);
        const double a = d.area[0] / (double(n) * n);
        q += a * x * x.transpose();
        area += a;
      }
  EXPECT_NEAR(area, d.area[0], 1e-9);
  const auto s = d.second_moment[0];
  const Eigen::Matrix3d exact{{s[0], s[1], s[2]}, {s[1], s[3], s[4]}, {s[2], s[4], s[5]}};
  EXPECT_LT((exact - q).norm(), 1e-4 * exact.norm());
}

TEST(PlaneFit, L2PlaneMinimisesL2EnergyAndEnergyMatchesClosedForm) {
  // A curved patch (paraboloid) with random perturbation: the L2 plane's
  // closed-form energy equals Σ eq.(1), and any perturbed plane does worse.
  std::mt19937 rng(7);
  std::normal_distribution<double> noise(0, 0.01);
  Mesh m = test::plane_grid(12, Vector3d(-1, -1, 0), Vector3d(2, 0, 0), Vector3d(0, 2, 0));
  for (auto& p : m.positions) p.z() = 0.3 * (p.x() * p.x() + 0.5 * p.y() * p.y()) + noise(rng);
  const FaceData d = compute_face_data(m);
  const PlaneMoments mom = plane_moments(d, all_faces(d));
  const Plane best = fit_plane_l2(mom);
  const double e = sum_l2(d, best);
  EXPECT_NEAR(plane_fit_energy_l2(mom), e, 1e-9 * e);
  for (int trial = 0; trial < 20; ++trial) {
    Plane q = best;
    q.normal = (q.normal + Vector3d(noise(rng), noise(rng), noise(rng))).normalized();
    q.point += Vector3d(noise(rng), noise(rng), noise(rng));
    EXPECT_GT(sum_l2(d, q), e);
  }
}

TEST(PlaneFit, L21NormalIsAreaWeightedMeanNormal) {
  Mesh m = test::plane_grid(6, Vector3d(0, 0, 0), Vector3d(1, 0, 0), Vector3d(0, 1, 0));
  for (auto& p : m.positions) p.z() = 0.2 * p.x() * p.x();
  const FaceData d = compute_face_data(m);
  Vector3d expected = Vector3d::Zero();
  for (std::size_t f = 0; f < d.size(); ++f) expected += d.area[f] * d.normal[f];
  const PlaneMoments mom = plane_moments(d, all_faces(d));
  const Plane p = fit_plane_l21(mom);
  EXPECT_LT((p.normal - expected.normalized()).norm(), 1e-12);
  double e = 0;
  for (std::size_t f = 0; f < d.size(); ++f) e += l21_error(p, d.normal[f], d.barycenter[f], d.area[f]);
  EXPECT_NEAR(plane_fit_energy_l21(mom), e, 1e-12);
}

TEST(PlaneFit, DegenerateDataGivesFinitePlanes) {
  // Zero area (all corners collinear), empty set, and a closed surface whose
  // normals cancel: every fit is finite with a unit normal.
  Mesh line;
  line.positions = {Vector3d(0, 0, 0), Vector3d(1, 1, 1), Vector3d(2, 2, 2)};
  line.triangles = {{0, 1, 2}};
  const FaceData dl = compute_face_data(line);
  const Mesh closed = test::cube(2);
  const FaceData dc = compute_face_data(closed);
  for (const PlaneMoments& mom :
       {plane_moments(dl, all_faces(dl)), PlaneMoments{}, plane_moments(dc, all_faces(dc))}) {
    for (const Plane& p : {fit_plane_l2(mom), fit_plane_l21(mom)}) {
      EXPECT_TRUE(p.point.allFinite());
      EXPECT_TRUE(p.normal.allFinite());
      EXPECT_NEAR(p.normal.norm(), 1.0, 1e-12);
    }
    EXPECT_TRUE(std::isfinite(plane_fit_energy_l2(mom)));
    EXPECT_TRUE(std::isfinite(plane_fit_energy_l21(mom)));
  }
}
