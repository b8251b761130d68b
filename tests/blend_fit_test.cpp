// B-spline machinery and the rolling-ball blend fit (paper §3.3).
#include <gtest/gtest.h>

#include <cmath>
#include <iostream>
#include <limits>
#include <numeric>
#include <optional>
#include <random>

#include "proxies/bspline.h"
#include "mesh/face_data.h"
#include "proxies/blend.h"
#include "proxies/cylinder.h"
#include "proxies/metric.h"
#include "hvsa/proxy.h"
#include "support/shapes.h"

using namespace hvsa;
using Eigen::Vector3d;

namespace {
// A 90° fillet of radius r swept by a ball whose centre runs along the
// parabola c(s) = (s, a s², 0), s in [-1, 1]: the surface points
// c + r (cos φ N + sin φ B), N the in-plane normal, B = z.
// More generally s in [s0, s1] and φ in [φ0, φ1].
Mesh parabola_fillet(double a, double r, int along, int around, double s0 = -1, double s1 = 1,
                     double phi0 = 0, double phi1 = 0.5 * M_PI) {
  Mesh m;
  for (int j = 0; j <= along; ++j) {
    const double s = s0 + (s1 - s0) * j / along;
    const Vector3d c(s, a * s * s, 0), T = Vector3d(1, 2 * a * s, 0).normalized();
    const Vector3d N(-T.y(), T.x(), 0), B(0, 0, 1);
    for (int i = 0; i <= around; ++i) {
      const double ph = phi0 + (phi1 - phi0) * i / around;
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

// The blend fitted to the whole mesh, in the mesh's coordinates.
std::optional<Blend> blend_of(const Mesh& m) {
  const FaceData d = compute_face_data(m);
  auto b = fit_blend(d, all(m));
  if (b)
    for (auto& c : b->control) c += d.origin;
  return b;
}

// A fillet placed by x ↦ scale·R·x + t, its parabola a, and its radius.
struct Placed {
  Mesh mesh;
  double a, r;
  Eigen::Matrix3d R = Eigen::Matrix3d::Identity();
  double scale = 1;
  Vector3d t = Vector3d::Zero();
};
Placed placed(const Mesh& m, double a, double r, const Eigen::Matrix3d& R, double scale, const Vector3d& t) {
  return {test::transformed(m, R, scale, t), a, r, R, scale, t};
}

// Largest and RMS |distance| of the vertices to the blend surface.
double worst_distance(const Blend& b, const Mesh& m) {
  double worst = 0;
  for (const auto& p : m.positions) worst = std::max(worst, std::abs(signed_distance(b, p)));
  return worst;
}
double rms_distance(const Blend& b, const Mesh& m) {
  double sum = 0;
  for (const auto& p : m.positions) sum += std::pow(signed_distance(b, p), 2);
  return std::sqrt(sum / m.positions.size());
}

// Distance of q (in the fillet's own frame) to the parabola (s, a s², 0):
// Newton on the foot parameter from s = q.x.
double distance_to_parabola(double a, const Vector3d& q) {
  double s = q.x();
  for (int i = 0; i < 60; ++i) {
    const double f = (s - q.x()) + 2 * a * s * (a * s * s - q.y());
    const double df = 1 + 2 * a * (3 * a * s * s - q.y());
    s -= f / df;
  }
  return (q - Vector3d(s, a * s * s, 0)).norm();
}

// Largest distance of the fitted centre path, sampled over the parameter span
// the vertices project to (inside [0, 1], away from the rays), to the true
// parabola, in the placed mesh's units.
double trajectory_error(const Blend& b, const Placed& f) {
  double lo = 1, hi = 0;
  for (const auto& p : f.mesh.positions) {
    const double t = detail::closest_on_extended_curve(b.control, p).t;
    lo = std::min(lo, t), hi = std::max(hi, t);
  }
  lo = std::max(lo, 0.0), hi = std::min(hi, 1.0);
  double worst = 0;
  for (int k = 0; k <= 200; ++k) {
    const Vector3d c = detail::curve_point(b.control, lo + (hi - lo) * k / 200);
    const Vector3d q = f.R.transpose() * (c - f.t) / f.scale;
    worst = std::max(worst, f.scale * distance_to_parabola(f.a, q));
  }
  return worst;
}

Eigen::Matrix3d rotation() {
  return Eigen::AngleAxisd(0.7, Vector3d(1, 2, -0.5).normalized()).toRotationMatrix();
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

// Long control polygons take the other storage and visiting paths of
// ExtendedCurve (more than 16 and more than 32 segments).
TEST(BSpline, ClosestPointOnLongCurvesMatchesDenseSampling) {
  for (int n : {18, 40}) {
    std::vector<Vector3d> P;
    for (int i = 0; i < n; ++i) P.emplace_back(0.3 * i, std::sin(0.7 * i), 0.2 * std::cos(1.3 * i));
    const detail::ExtendedCurve curve(P);
    std::mt19937 rng(n);
    std::uniform_real_distribution<double> u(-1, 1);
    for (int trial = 0; trial < 100; ++trial) {
      const Vector3d p(0.3 * (n - 1) * (u(rng) + 1) / 2, 2 * u(rng), 2 * u(rng));
      double brute = INFINITY;
      for (int i = 0; i <= 40000; ++i) brute = std::min(brute, (detail::curve_point(P, i / 40000.0) - p).norm());
      for (int e = 0; e < 2; ++e) {
        const Vector3d o = e ? P.back() : P.front();
        const Vector3d d = e ? Vector3d(P[n - 1] - P[n - 2]) : Vector3d(P[0] - P[1]);
        brute = std::min(brute, (o + std::max(0.0, (p - o).dot(d) / d.squaredNorm()) * d - p).norm());
      }
      const auto c = curve.closest(p);
      EXPECT_LE(c.distance, brute + 1e-9) << "n " << n << " trial " << trial;
      EXPECT_GT(c.distance, brute - 1e-3);  // sampling resolution
      EXPECT_NEAR((c.point - p).norm(), c.distance, 1e-12);
      EXPECT_EQ(c.distance, detail::closest_on_extended_curve(P, p).distance);
    }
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

// The fillet's vertices lie exactly on the tube of radius r around a
// parabola, a clamped uniform quadratic B-spline for any number of segments:
// the refinement converges to the exact blend. Tolerances 1e-9·r for the
// radius, every vertex's distance and the centre path (inside the span the
// vertices project to); observed ≈ 3e-11·r at worst.
TEST(BlendFit, ExactFilletsAreRecoveredToRounding) {
  const double r = 0.2;
  const Eigen::Matrix3d I = Eigen::Matrix3d::Identity();
  const std::vector<std::pair<const char*, Placed>> cases = {
      {"parabola", placed(parabola_fillet(0.3, r, 120, 12), 0.3, r, I, 1, Vector3d::Zero())},
      {"straight", placed(parabola_fillet(0.0, r, 120, 12), 0.0, r, I, 1, Vector3d::Zero())},
      // An asymmetric span of the parabola in a tilted plane, off the
      // origin, the profile swept over 135° from below the plane of the path.
      {"tilted", placed(parabola_fillet(0.3, r, 150, 16, -0.6, 1.4, -M_PI / 4, M_PI / 2), 0.3, r,
                        rotation(), 1, Vector3d(0.3, -1.2, 2.0))},
  };
  for (const auto& [name, f] : cases) {
    SCOPED_TRACE(name);
    const auto b = blend_of(f.mesh);
    ASSERT_TRUE(b);
    EXPECT_NEAR(b->radius, r, 1e-9 * r);
    EXPECT_LE(worst_distance(*b, f.mesh), 1e-9 * r);
    EXPECT_LE(trajectory_error(*b, f), 1e-9 * r);
  }
}

// Seeded Gaussian noise σ = 1 % of r on every vertex coordinate: radius
// within 1 % of r (observed ≈ 0.2 %), RMS vertex distance within 1.5 σ (the
// noise's own normal component is σ; observed ≈ 0.97 σ) and the centre path
// within 2 % of r of the parabola (observed ≤ 0.7 %).
TEST(BlendFit, NoisyFilletsAreFittedWithinTheNoise) {
  const double r = 0.2, sigma = 0.01 * r;
  for (double a : {0.3, 0.0})
    for (unsigned seed : {1u, 2u, 3u}) {
      SCOPED_TRACE(testing::Message() << "a = " << a << ", seed " << seed);
      const Placed f = placed(test::with_noise(parabola_fillet(a, r, 120, 12), sigma, seed), a, r,
                              Eigen::Matrix3d::Identity(), 1, Vector3d::Zero());
      const auto b = blend_of(f.mesh);
      ASSERT_TRUE(b);
      EXPECT_NEAR(b->radius, r, 0.01 * r);
      EXPECT_LE(rms_distance(*b, f.mesh), 1.5 * sigma);
      EXPECT_LE(trajectory_error(*b, f), 0.02 * r);
    }
}

// The exact fillet moved rigidly (rotation, translation 1e3) and scaled
// uniformly (×7.5, ×1e-3): the radius scales with it within 1e-8 relative,
// and every vertex's distance and the centre path stay within 1e-9 of the
// scaled radius (the fit is exact in every placement).
TEST(BlendFit, FitIsInvariantUnderRigidMotionAndScaling) {
  const double r = 0.2;
  const Mesh base = parabola_fillet(0.3, r, 120, 12);
  const auto b0 = blend_of(base);
  ASSERT_TRUE(b0);
  const Vector3d far(1e3, -0.7e3, 0.4e3);
  struct Motion {
    double scale;
    Eigen::Matrix3d R;
    Vector3d t;
  };
  const std::vector<Motion> motions = {{1.0, rotation(), far},
                                       {7.5, rotation(), far},
                                       {1e-3, rotation(), Vector3d(0.2, 0.1, -0.3)},
                                       {7.5, Eigen::Matrix3d::Identity(), Vector3d::Zero()}};
  for (const auto& [scale, R, t] : motions) {
    SCOPED_TRACE(testing::Message() << "scale " << scale << ", |t| " << t.norm());
    const Placed f = placed(base, 0.3, r, R, scale, t);
    const auto b = blend_of(f.mesh);
    ASSERT_TRUE(b);
    EXPECT_NEAR(b->radius / scale, b0->radius, 1e-8 * b0->radius);
    // Distances consistent: vertex by vertex, the scaled-back distance to the
    // moved fit equals the distance to the original fit.
    double worst = 0;
    for (std::size_t v = 0; v < base.positions.size(); ++v)
      worst = std::max(worst, std::abs(signed_distance(*b, f.mesh.positions[v]) / scale -
                                       signed_distance(*b0, base.positions[v])));
    EXPECT_LE(worst, 1e-9 * r);
    EXPECT_LE(worst_distance(*b, f.mesh), 1e-9 * scale * r);
    EXPECT_LE(trajectory_error(*b, f), 1e-9 * scale * r);
  }
}


// Grown from the band's refined cylinder, the blend's path bends as the
// torus's circle: one parabola for a 50° arc of it, its vertices within
// 0.5 % r RMS and 2 % r at worst (measured 0.40 % and 1.36 %: the parabola's
// own gap to the circle), a twentieth of the best cylinder's RMS (measured
// 0.018), and its radius within 0.1 % (0.008 %).
TEST(BlendFit, GrownFromACylinderFollowsABentBand) {
  const double R = 2.6, r = 0.19;
  const double arc = 25 * M_PI / 180, band = M_PI / 3;  // half-angles around the axis and the tube
  const Mesh m = test::torus_patch(Torus{Vector3d::Zero(), Vector3d::UnitZ(), R, r}, -arc, arc, 60, -band, band, 12);
  const FaceData d = compute_face_data(m);
  const auto cylinder = fit_cylinder(d, all(m), {}, FitOptions{});
  ASSERT_TRUE(cylinder);
  auto grown = detail::blend_from_cylinder(d, all(m), *cylinder, FitOptions{});
  ASSERT_TRUE(grown);
  for (auto& c : grown->control) c += d.origin;
  Cylinder world = *cylinder;
  world.point += d.origin;
  double cylinder_rms = 0;
  for (const auto& p : m.positions) cylinder_rms += std::pow(signed_distance(world, p), 2);
  cylinder_rms = std::sqrt(cylinder_rms / m.positions.size());
  const double blend_rms = rms_distance(*grown, m), blend_worst = worst_distance(*grown, m);
  std::cout << "[ grown    ] torus band R " << R << " r " << r << ": blend RMS " << blend_rms / r << " r, worst "
            << blend_worst / r << " r, radius " << grown->radius << "; cylinder RMS " << cylinder_rms / r << " r\n";
  EXPECT_LT(blend_rms, 5e-3 * r);
  EXPECT_LT(blend_worst, 2e-2 * r);
  EXPECT_LT(blend_rms, 0.05 * cylinder_rms);
  EXPECT_NEAR(grown->radius, r, 1e-3 * r);
}

// Fewer faces than fit_blend's two windows: no grown blend (and the same
// start on the same band, finer, gives one).
TEST(BlendFit, GrownFromACylinderNeedsTwoWindowsOfFaces) {
  const Cylinder c{Vector3d(2.6, 0, 0), Vector3d::UnitY(), 0.19};
  const Torus t{Vector3d::Zero(), Vector3d::UnitZ(), 2.6, 0.19};
  const double arc = 10 * M_PI / 180, band = M_PI / 3;
  const Mesh coarse = test::torus_patch(t, -arc, arc, 4, -band, band, 4);  // 32 faces
  EXPECT_FALSE(detail::blend_from_cylinder(compute_face_data(coarse), all(coarse), c, FitOptions{}));
  const Mesh fine = test::torus_patch(t, -arc, arc, 30, -band, band, 12);  // 720 faces
  const FaceData d = compute_face_data(fine);
  Cylinder local = c;
  local.point -= d.origin;
  EXPECT_TRUE(detail::blend_from_cylinder(d, all(fine), local, FitOptions{}));
}

// A degenerate cylinder (zero or non-finite axis, radius zero or NaN) gives
// no grown blend, never one with NaN in it.
TEST(BlendFit, GrownFromADegenerateCylinderGivesNone) {
  const double arc = 25 * M_PI / 180, band = M_PI / 3;
  const Mesh m = test::torus_patch(Torus{Vector3d::Zero(), Vector3d::UnitZ(), 2.6, 0.19}, -arc, arc, 60, -band, band, 12);
  const FaceData d = compute_face_data(m);
  const double nan = std::numeric_limits<double>::quiet_NaN();
  for (const Cylinder& c : {Cylinder{Vector3d::Zero(), Vector3d::Zero(), 0.19},
                            Cylinder{Vector3d::Zero(), Vector3d(nan, 1, 0), 0.19},
                            Cylinder{Vector3d(nan, 0, 0), Vector3d::UnitY(), 0.19},
                            Cylinder{Vector3d::Zero(), Vector3d::UnitY(), 0.0},
                            Cylinder{Vector3d::Zero(), Vector3d::UnitY(), nan}})
    EXPECT_FALSE(detail::blend_from_cylinder(d, all(m), c, FitOptions{}));
}
