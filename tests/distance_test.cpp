// measure_distance against surfaces whose distances are known exactly or
// within a bound (sphere tessellations).
#include <gtest/gtest.h>
#include <tbb/global_control.h>

#include <cmath>
#include <filesystem>
#include <string>

#include "hvsa/distance.h"
#include "hvsa/errors.h"
#include "hvsa/io.h"
#include "support/shapes.h"

namespace {

using hvsa::DistanceOptions;
using hvsa::DistanceReport;
using hvsa::Mesh;
using hvsa::measure_distance;
using hvsa::OneSidedDistance;
using Eigen::Vector3d;
namespace t = hvsa::test;

DistanceOptions with_samples(std::size_t n, std::uint64_t seed = 0) {
  DistanceOptions o;
  o.samples = n;
  o.seed = seed;
  return o;
}

/// A tilted, non-square planar grid.
Mesh tilted_grid() {
  return t::plane_grid(6, Vector3d(0.3, -0.2, 0.1), Vector3d(1, 0.5, 0), Vector3d(-0.2, 0.4, 1));
}

/// 4×4 grid over [-1, 1]² with its centre vertex raised by h.
Mesh bump(double h) {
  Mesh m = t::plane_grid(4, Vector3d(-1, -1, 0), Vector3d(2, 0, 0), Vector3d(0, 2, 0));
  m.positions[12].z() = h;  // vertex (2, 2) of the 5 × 5 vertex grid, at the origin
  return m;
}
Mesh flat() { return bump(0); }

void expect_one_sided_near(const OneSidedDistance& got, const OneSidedDistance& want, double rel,
                           double scale = 1) {
  EXPECT_NEAR(got.max * scale, want.max, rel * want.max);
  EXPECT_NEAR(got.mean * scale, want.mean, rel * want.mean);
  EXPECT_NEAR(got.rms * scale, want.rms, rel * want.rms);
  EXPECT_EQ(got.samples, want.samples);
}

TEST(Distance, AMeshToItselfIsZero) {
  const Mesh meshes[] = {t::cube(4), tilted_grid(), t::sphere_cap(Vector3d(0.1, 0.2, 0.3), 2, M_PI, 20, 40),
                         t::with_noise(t::plane_grid(10, Vector3d::Zero(), Vector3d(1, 0, 0),
                                                     Vector3d(0, 1, 0)), 0.05, 3),
                         // Far from the origin: coordinates lose digits unless centred.
                         t::translated(t::with_noise(t::cube(4), 0.01, 5), Vector3d(1e6, -2e6, 3e6))};
  for (const Mesh& m : meshes) {
    const DistanceReport r = measure_distance(m, m, with_samples(20000));
    EXPECT_GT(r.diagonal, 1);
    EXPECT_LE(r.hausdorff, 1e-12 * r.diagonal);
    EXPECT_LE(r.a_to_b.max, 1e-12 * r.diagonal);
    EXPECT_LE(r.b_to_a.max, 1e-12 * r.diagonal);
    EXPECT_LE(r.rms, 1e-12 * r.diagonal);
    EXPECT_GE(r.a_to_b.samples, 20000 + m.num_vertices());
    EXPECT_EQ(r.a_to_b.samples, r.b_to_a.samples);
  }
}

TEST(Distance, ARealMeshToItselfIsZero) {
  const std::string path = std::string(HVSA_CGAL_MESHES) + "/fandisk.off";
  if (!std::filesystem::exists(path)) GTEST_SKIP() << path << " not found";
  const Mesh m = hvsa::read_mesh(path);
  const DistanceReport r = measure_distance(m, m);
  EXPECT_LE(r.hausdorff, 1e-12 * r.diagonal);
  EXPECT_GE(r.a_to_b.samples, 200000 + m.num_vertices());
}

TEST(Distance, APlaneShiftedAlongItsNormalIsAtTheShiftEverywhere) {
  const Mesh a = tilted_grid();
  const Vector3d n = (a.positions[1] - a.positions[0]).cross(a.positions[7] - a.positions[0]).normalized();
  const double delta = 0.01;
  const DistanceReport r = measure_distance(a, t::translated(a, delta * n), with_samples(5000));
  EXPECT_NEAR(r.hausdorff, delta, 1e-9 * delta);
  EXPECT_NEAR(r.rms, delta, 1e-9 * delta);
  for (const OneSidedDistance& d : {r.a_to_b, r.b_to_a}) {
    EXPECT_NEAR(d.max, delta, 1e-9 * delta);
    EXPECT_NEAR(d.mean, delta, 1e-9 * delta);
    EXPECT_NEAR(d.rms, delta, 1e-9 * delta);
  }
}

TEST(Distance, ConcentricSpheresAreAtTheRadiusDifferenceWithinTheChordError) {
  // Vertices on the spheres of radius 1 and R = 1 + delta. A triangle with
  // vertices on the unit sphere and longest edge L stays at least
  // sqrt(1 - L²/3) from the centre (its circumradius is at most L/√3, or its
  // closest point to the centre is on an edge), so every point of either mesh
  // is within eps = 1 - sqrt(1 - L²/3) (relative) inside its sphere, and each
  // distance is within [delta - R eps, delta + eps].
  const double delta = 0.05, R = 1 + delta;
  const Mesh a = t::sphere_cap(Vector3d::Zero(), 1, M_PI, 60, 120);
  const Mesh b = t::sphere_cap(Vector3d::Zero(), R, M_PI, 60, 120);
  double longest = 0;
  for (const auto& f : a.triangles)
    for (int k = 0; k < 3; ++k)
      longest = std::max(longest, (a.positions[f[k]] - a.positions[f[(k + 1) % 3]]).norm());
  const double eps = 1 - std::sqrt(1 - longest * longest / 3);
  ASSERT_LT(eps, 0.02 * delta) << "the tessellation is fine enough for the test to mean something";
  const DistanceReport r = measure_distance(a, b, with_samples(50000));
  EXPECT_NEAR(r.hausdorff, delta, R * eps);
  EXPECT_NEAR(r.rms, delta, R * eps);
  for (const OneSidedDistance& d : {r.a_to_b, r.b_to_a}) {
    EXPECT_NEAR(d.max, delta, R * eps);
    EXPECT_NEAR(d.mean, delta, R * eps);
    EXPECT_LE(d.mean, d.rms);
    EXPECT_LE(d.rms, d.max);
  }
}

TEST(Distance, AFarTriangleIsSeenFromOneSideOnlyAndMeasuredExactly) {
  const Mesh square = t::plane_grid(4, Vector3d::Zero(), Vector3d(1, 0, 0), Vector3d(0, 1, 0));
  Mesh far;
  far.positions = {Vector3d(3, 0, 2), Vector3d(4, 0, 2), Vector3d(3, 1, 2)};
  far.triangles = {{0, 1, 2}};
  const Mesh with_far = t::concatenate(square, far);
  const DistanceReport r = measure_distance(square, with_far, with_samples(30000));
  EXPECT_LE(r.a_to_b.max, 1e-14);
  EXPECT_LE(r.a_to_b.mean, 1e-14);
  // Farthest point of the triangle: the corner (4, 0, 2), closest to (1, 0, 0).
  EXPECT_NEAR(r.b_to_a.max, std::sqrt(13.0), 1e-12);
  EXPECT_DOUBLE_EQ(r.hausdorff, r.b_to_a.max);
  // A third of the area is on the triangle, every point of it between √8 and √13 away.
  EXPECT_GT(r.b_to_a.mean, std::sqrt(8.0) / 3 * (1 - 1e-3));
  EXPECT_LT(r.b_to_a.mean, std::sqrt(13.0) / 3);
  EXPECT_GT(r.b_to_a.rms, r.b_to_a.mean);
}

TEST(Distance, ABumpIsMeasuredAtItsApex) {
  const double h = 0.25;
  const DistanceReport r = measure_distance(flat(), bump(h), with_samples(20000));
  EXPECT_NEAR(r.b_to_a.max, h, 1e-15);
  // From the flat side, the point under the apex is closer to the slopes.
  EXPECT_GT(r.a_to_b.max, 0.5 * h);
  EXPECT_LT(r.a_to_b.max, 0.95 * h);
  EXPECT_LT(r.a_to_b.mean, r.b_to_a.mean);
  EXPECT_EQ(r.hausdorff, r.b_to_a.max);
  EXPECT_NEAR(r.diagonal, std::sqrt(8.0), 1e-15) << "the diagonal is A's";
}

TEST(Distance, ZeroAreaFacesAreIgnored) {
  // A needle and a collapsed triangle far away count neither as samples nor as targets.
  Mesh junk;
  junk.positions = {Vector3d(9, 9, 9), Vector3d(10, 9, 9), Vector3d(11, 9, 9)};
  junk.triangles = {{0, 1, 2}, {0, 0, 1}};
  const Mesh with_junk = t::concatenate(flat(), junk);
  const DistanceReport r = measure_distance(with_junk, flat(), with_samples(1000));
  EXPECT_LE(r.hausdorff, 1e-15);
  EXPECT_EQ(r.a_to_b.samples, r.b_to_a.samples);

  EXPECT_THROW(
      {
        try {
          measure_distance(flat(), junk);
        } catch (const hvsa::InputError& e) {
          EXPECT_STREQ(e.what(), "mesh has no face of positive area");
          throw;
        }
      },
      hvsa::InputError);
  EXPECT_THROW(measure_distance(junk, flat()), hvsa::InputError);
}

TEST(Distance, TheSameSeedGivesTheSameNumbersWhateverTheThreads) {
  const Mesh a = t::with_noise(tilted_grid(), 0.01, 7), b = tilted_grid();
  const DistanceReport first = measure_distance(a, b, with_samples(30000, 5));
  DistanceReport single;
  {
    tbb::global_control one(tbb::global_control::max_allowed_parallelism, 1);
    single = measure_distance(a, b, with_samples(30000, 5));
  }
  for (const DistanceReport& r : {measure_distance(a, b, with_samples(30000, 5)), single}) {
    EXPECT_EQ(r.a_to_b.max, first.a_to_b.max);
    EXPECT_EQ(r.a_to_b.mean, first.a_to_b.mean);
    EXPECT_EQ(r.b_to_a.rms, first.b_to_a.rms);
    EXPECT_EQ(r.rms, first.rms);
  }
  const DistanceReport other = measure_distance(a, b, with_samples(30000, 6));
  EXPECT_NE(other.a_to_b.mean, first.a_to_b.mean) << "the seed moves the samples";
  EXPECT_NEAR(other.a_to_b.mean, first.a_to_b.mean, 0.02 * first.a_to_b.mean);
  EXPECT_EQ(other.a_to_b.max, first.a_to_b.max) << "reached at a vertex, sampled by every seed";
}

TEST(Distance, FarFromTheOriginOrTinyTheNumbersScale) {
  const Mesh a = flat(), b = bump(0.25);
  const DistanceReport ref = measure_distance(a, b, with_samples(20000));
  const Vector3d offset(1e6, -1e6, 1e6);
  const DistanceReport far = measure_distance(t::translated(a, offset), t::translated(b, offset),
                                              with_samples(20000));
  expect_one_sided_near(far.a_to_b, ref.a_to_b, 1e-6);
  expect_one_sided_near(far.b_to_a, ref.b_to_a, 1e-6);
  EXPECT_NEAR(far.hausdorff, ref.hausdorff, 1e-6 * ref.hausdorff);

  const double s = 1e-30;
  const auto I = Eigen::Matrix3d::Identity();
  const DistanceReport tiny =
      measure_distance(t::transformed(a, I, s, Vector3d(s, 0, 0)), t::transformed(b, I, s, Vector3d(s, 0, 0)),
                       with_samples(20000));
  expect_one_sided_near(tiny.a_to_b, ref.a_to_b, 1e-9, 1 / s);
  expect_one_sided_near(tiny.b_to_a, ref.b_to_a, 1e-9, 1 / s);
}

/// The same surface with each triangle's corners rotated: different
/// triangles, so measure_distance cannot pair it with another mesh's.
Mesh rotated_corners(Mesh m) {
  for (auto& t : m.triangles) t = {t[1], t[2], t[0]};
  return m;
}

TEST(Distance, AMeshWithMovedVerticesMeasuresAsAnyOtherMesh) {
  // b is a with its vertices moved (as projected.ply is to the input): the
  // search starts from each sample's counterpart on b. It must give the
  // distances of the search without one, including where the counterpart
  // is on no face of positive area (the far triangle, a needle in b) and
  // where b's frame is far from a's (b's spike moves its box).
  Mesh a = t::with_noise(t::plane_grid(12, Vector3d::Zero(), Vector3d(1, 0, 0), Vector3d(0, 1, 0)), 0.02, 4);
  Mesh b = t::with_noise(a, 0.05, 9);
  b.positions[40].z() += 3;  // a spike
  Mesh far_a, far_b;
  far_a.positions = {Vector3d(9, 9, 9), Vector3d(10, 9, 9), Vector3d(10, 10, 9)};
  far_b.positions = {Vector3d(9, 9, 9.1), Vector3d(10, 9, 9.1), Vector3d(11, 9, 9.1)};
  far_a.triangles = far_b.triangles = {{0, 1, 2}};
  a = t::concatenate(a, far_a);
  b = t::concatenate(b, far_b);
  for (std::size_t samples : {0, 5000}) {
    const DistanceReport paired = measure_distance(a, b, with_samples(samples, 3));
    const DistanceReport alone = measure_distance(a, rotated_corners(b), with_samples(samples, 3));
    const DistanceReport back = measure_distance(b, a, with_samples(samples, 3));
    const DistanceReport back_alone = measure_distance(b, rotated_corners(a), with_samples(samples, 3));
    // Rotated corners move the area samples of the rotated mesh, so each
    // pair compares the way out of the mesh that keeps its samples.
    for (const auto& [x, y] : {std::pair{paired, alone}, std::pair{back, back_alone}}) {
      EXPECT_EQ(x.a_to_b.samples, y.a_to_b.samples);
      EXPECT_NEAR(x.a_to_b.max, y.a_to_b.max, 1e-12);
      EXPECT_NEAR(x.a_to_b.mean, y.a_to_b.mean, 1e-12);
      EXPECT_NEAR(x.a_to_b.rms, y.a_to_b.rms, 1e-12);
    }
    // The far triangle's corners are about 12 from b's surface, not 0.1
    // from b's needle.
    EXPECT_GT(paired.a_to_b.max, 9);
  }
}

TEST(Distance, WithoutAreaSamplesVerticesAndMidpointsRemain) {
  const DistanceReport r = measure_distance(flat(), bump(0.25), with_samples(0));
  // 25 vertices and 56 edges each.
  EXPECT_EQ(r.a_to_b.samples, 81u);
  EXPECT_EQ(r.b_to_a.samples, 81u);
  EXPECT_NEAR(r.b_to_a.max, 0.25, 1e-15);
  EXPECT_GT(r.a_to_b.mean, 0);
}

}  // namespace
