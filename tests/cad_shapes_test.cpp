// The labelled CAD meshes (support/cad_shapes.h, support/cad_parts.h) are
// what they claim: closed, watertight, consistently oriented outwards, of the
// stated genus, every vertex on the exact surface of each of its patches,
// every face facing the way its surface's outward normal does, and of the
// analytic area and volume up to the tessellation's (quadratic) error.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <functional>
#include <map>
#include <numeric>
#include <string>
#include <type_traits>
#include <variant>
#include <vector>

#include "support/cad_generator.h"
#include "support/cad_parts.h"
#include "support/cad_shapes.h"

using namespace hvsa;
using Eigen::Vector3d;

namespace {

struct Case {
  std::string label;
  int genus;
  double res;
  double stretch;  // 1: isotropic
  double min_radius;  // of the curved patches: the chord error's scale
  std::function<test::LabelledMesh(double res)> make;
};

// Generated part `seed` (cad_generator.h) at its own resolution and stretch;
// the least radius of curvature is the fillet's, the bore's or the step's.
Case generated(std::uint64_t seed) {
  const test::CadPartParameters p = test::cad_part_parameters(seed);
  const double min_radius = std::min({p.fillet_radius, p.hole_radius, p.step_radius});
  return {"generated_part_" + std::to_string(seed), 1, p.res, p.stretch, min_radius, [seed](double r) {
            test::CadPartParameters q = test::cad_part_parameters(seed);
            q.res = r;
            return test::cad_part(q, "part_" + std::to_string(seed));
          }};
}

const std::vector<Case>& cases() {
  using namespace hvsa::test;
  static const std::vector<Case> all = {
      {"rounded_box", 0, 22, 1, 0.25, [](double r) { return rounded_box(2.0, 1.5, 1.0, 0.25, r); }},
      {"rounded_box_small", 0, 14, 1, 0.15, [](double r) { return rounded_box(1.0, 0.8, 0.6, 0.15, r); }},
      {"capped_cylinder", 0, 28, 1, 0.5, [](double r) { return capped_cylinder(0.5, 1.5, r); }},
      {"filleted_boss", 0, 20, 1, 0.15, [](double r) { return filleted_boss(1.0, 0.3, 0.4, 0.6, 0.15, r); }},
      {"ball_ended_rod", 0, 30, 1, 0.3, [](double r) { return ball_ended_rod(0.3, 2.0, r); }},
      {"chamfered_box_30", 1, 20, 1, 0.25, [](double r) { return chamfered_box(30, 2.0, 1.6, 1.0, 0.25, 0.15, r); }},
      {"chamfered_box_45", 1, 20, 1, 0.25, [](double r) { return chamfered_box(45, 2.0, 1.6, 1.0, 0.25, 0.15, r); }},
      {"chamfered_box_60", 1, 20, 1, 0.25, [](double r) { return chamfered_box(60, 2.0, 1.6, 1.0, 0.25, 0.15, r); }},
      {"countersunk_plate_82", 2, 20, 1, 0.2, [](double r) { return countersunk_plate(82, 2, 1.0, 0.4, 0.2, 0.4, r); }},
      {"countersunk_plate_90", 2, 20, 1, 0.2, [](double r) { return countersunk_plate(90, 2, 1.0, 0.4, 0.2, 0.4, r); }},
      {"countersunk_plate_90_one", 1, 20, 1, 0.2, [](double r) { return countersunk_plate(90, 1, 1.0, 0.4, 0.2, 0.4, r); }},
      {"cylinder_with_fillet", 0, 20, 1, 0.15, [](double r) { return cylinder_with_fillet(1.0, 0.3, 0.4, 0.6, 0.15, r, 1); }},
      {"cylinder_with_fillet_x5", 0, 20, 5, 0.15, [](double r) { return cylinder_with_fillet(1.0, 0.3, 0.4, 0.6, 0.15, r, 5); }},
      {"cone_frustum_10", 0, 24, 1, 0.424, [](double r) { return cone_frustum_with_caps(10, 0.6, 1.0, r, 1); }},
      {"cone_frustum_20", 0, 24, 1, 0.236, [](double r) { return cone_frustum_with_caps(20, 0.6, 1.0, r, 1); }},
      {"cone_frustum_35", 0, 24, 1, 0.18, [](double r) { return cone_frustum_with_caps(35, 0.6, 0.6, r, 1); }},
      {"cone_frustum_20_x5", 0, 24, 5, 0.236, [](double r) { return cone_frustum_with_caps(20, 0.6, 1.0, r, 5); }},
      generated(0), generated(1), generated(2), generated(3),
  };
  return all;
}

const Case& find_case(const std::string& label) {
  for (const Case& c : cases())
    if (c.label == label) return c;
  throw std::invalid_argument(label);
}

double signed_volume(const Mesh& m) {
  double v = 0;
  for (const auto& t : m.triangles)
    v += m.positions[t[0]].dot(m.positions[t[1]].cross(m.positions[t[2]])) / 6;
  return v;
}

double area(const Mesh& m) {
  double a = 0;
  for (const auto& t : m.triangles)
    a += 0.5 * (m.positions[t[1]] - m.positions[t[0]]).cross(m.positions[t[2]] - m.positions[t[0]]).norm();
  return a;
}

int components(const Mesh& m) {
  std::vector<int> parent(m.num_vertices());
  std::iota(parent.begin(), parent.end(), 0);
  std::function<int(int)> root = [&](int v) { return parent[v] == v ? v : parent[v] = root(parent[v]); };
  for (const auto& t : m.triangles)
    for (int k = 0; k < 3; ++k) parent[root(t[k])] = root(t[(k + 1) % 3]);
  int count = 0;
  for (int v = 0; v < int(parent.size()); ++v) count += root(v) == v;
  return count;
}

class CadShape : public ::testing::TestWithParam<std::string> {};

// Each directed edge once and its reverse once: two faces per edge, opposite
// orientations. One component, every vertex used, V − E + F = 2 − 2·genus.
TEST_P(CadShape, ClosedOrientedManifoldOfItsGenus) {
  const Case& c = find_case(GetParam());
  const auto s = c.make(c.res);
  const Mesh& m = s.mesh;
  std::map<std::pair<int, int>, int> directed;
  std::vector<int> used(m.num_vertices(), 0);
  for (const auto& t : m.triangles)
    for (int k = 0; k < 3; ++k) {
      ++directed[{t[k], t[(k + 1) % 3]}];
      used[t[k]] = 1;
    }
  int bad = 0;
  for (const auto& [e, n] : directed) {
    const auto back = directed.find({e.second, e.first});
    if (n != 1 || back == directed.end() || back->second != 1) ++bad;
  }
  EXPECT_EQ(bad, 0) << c.label << ": directed edges not paired once with their reverse";
  EXPECT_EQ(std::count(used.begin(), used.end(), 0), 0) << c.label << ": unused vertices";
  EXPECT_EQ(components(m), 1) << c.label;
  const long V = long(m.num_vertices()), E = long(directed.size()) / 2, F = long(m.num_faces());
  EXPECT_EQ(V - E + F, 2 - 2 * c.genus) << c.label << ": Euler characteristic";
}

// Per-patch data is complete and consistent; each proxy is of the patch's
// type.
TEST_P(CadShape, PatchDataConsistent) {
  const Case& c = find_case(GetParam());
  const auto s = c.make(c.res);
  const int P = s.num_patches();
  ASSERT_EQ(int(s.patch.size()), int(s.mesh.num_faces()));
  ASSERT_EQ(int(s.patch_radius.size()), P);
  ASSERT_EQ(int(s.patch_proxy.size()), P);
  ASSERT_EQ(int(s.patch_orientation.size()), P);
  ASSERT_EQ(int(s.patch_distance.size()), P);
  std::vector<int> faces(P, 0);
  for (int p : s.patch) {
    ASSERT_TRUE(p >= 0 && p < P);
    ++faces[p];
  }
  for (int p = 0; p < P; ++p) {
    EXPECT_GT(faces[p], 0) << c.label << " patch " << p;
    EXPECT_TRUE(is_valid(s.patch_proxy[p])) << c.label << " patch " << p;
    EXPECT_TRUE(s.patch_orientation[p] == 1 || s.patch_orientation[p] == -1);
    const ProxyType got = type_of(s.patch_proxy[p]);
    EXPECT_EQ(got, s.patch_type[p])
        << c.label << " patch " << p << ": " << type_name(got) << " for " << type_name(s.patch_type[p]);
    // The radius is the proxy's own.
    const double radius = std::visit(
        [](const auto& q) -> double {
          using T = std::decay_t<decltype(q)>;
          if constexpr (std::is_same_v<T, Sphere> || std::is_same_v<T, Cylinder>) return q.radius;
          else if constexpr (std::is_same_v<T, Torus>) return q.minor_radius;
          else return 0.0;
        },
        s.patch_proxy[p]);
    EXPECT_NEAR(s.patch_radius[p], radius, 1e-12) << c.label << " patch " << p;
  }
}

// Vertices on their patches' exact surfaces, faces facing the surfaces'
// outward normals, area and volume the analytic ones.
TEST_P(CadShape, OnExactSurfacesWithAnalyticMeasures) {
  const Case& c = find_case(GetParam());
  const auto s = c.make(c.res);
  const Mesh& m = s.mesh;
  const double diag = bounding_box_diagonal(m);
  double worst = 0, worst_fn = 0, min_dot = 1;
  for (std::size_t f = 0; f < m.num_faces(); ++f) {
    const int p = s.patch[f];
    const auto& t = m.triangles[f];
    for (int v : t) {
      worst = std::max(worst, std::abs(signed_distance(s.patch_proxy[p], m.positions[v])));
      worst_fn = std::max(worst_fn, s.patch_distance[p](m.positions[v]));
    }
    const Vector3d a = m.positions[t[0]], b = m.positions[t[1]], d = m.positions[t[2]];
    const Vector3d n = (b - a).cross(d - a).normalized();
    const Vector3d outward = s.patch_orientation[p] * normal_at(s.patch_proxy[p], (a + b + d) / 3);
    min_dot = std::min(min_dot, n.dot(outward));
  }
  const double volume_error = signed_volume(m) / s.exact_volume - 1;
  const double area_error = area(m) / s.exact_area - 1;
  std::printf("[ shape    ] %-26s %6zu faces %2d patches  volume %+.3e  area %+.3e  "
              "max |d|/diag %.1e  min normal dot %.3f\n",
              c.label.c_str(), m.num_faces(), s.num_patches(), volume_error, area_error, worst / diag, min_dot);
  EXPECT_LT(worst, 1e-12 * diag) << c.label << ": vertex off its patch's proxy";
  EXPECT_LT(worst_fn, 1e-12 * diag) << c.label << ": vertex off its patch_distance surface";
  EXPECT_GT(min_dot, 0.0) << c.label << ": a face turned against its surface's outward normal";
  // An inscribed polygon of segment θρ loses θ²/6 of its disc; a doubly
  // curved patch loses about that along each direction: at most θ²/3 of a
  // curved part's volume and area, θ = h/ρ at segment length h = stretch/res
  // and ρ the least radius of curvature.
  const double theta = c.stretch / c.res / c.min_radius, chord = theta * theta / 3;
  EXPECT_LT(std::abs(volume_error), chord) << c.label;
  EXPECT_LT(std::abs(area_error), chord) << c.label;
}

// The tessellation error is quadratic in the segment length, so the
// Richardson extrapolation of r and 2·r, (4·X(2r) − X(r)) / 3, is
// far nearer the analytic value than either: a wrong exact_area or
// exact_volume, or a generator that misses a part, leaves it off.
TEST_P(CadShape, AreaAndVolumeConvergeToTheAnalyticValues) {
  const Case& c = find_case(GetParam());
  // At 2·res and 4·res: stretched or coarse cases are not yet in the
  // quadratic regime at res (a fillet one or two segments wide).
  const auto coarse = c.make(2 * c.res), fine = c.make(4 * c.res);
  const double v = (4 * signed_volume(fine.mesh) - signed_volume(coarse.mesh)) / 3 / coarse.exact_volume - 1;
  const double a = (4 * area(fine.mesh) - area(coarse.mesh)) / 3 / coarse.exact_area - 1;
  std::printf("[ extrap.  ] %-26s volume %+.3e  area %+.3e\n", c.label.c_str(), v, a);
  EXPECT_LT(std::abs(v), 5e-4) << c.label;
  EXPECT_LT(std::abs(a), 5e-4) << c.label;
}

std::vector<std::string> labels() {
  std::vector<std::string> out;
  for (const Case& c : cases()) out.push_back(c.label);
  return out;
}

INSTANTIATE_TEST_SUITE_P(All, CadShape, ::testing::ValuesIn(labels()),
                         [](const ::testing::TestParamInfo<std::string>& param) { return param.param; });

// The aspect ratio (longest over shortest edge) of the faces of the
// stretched patch: about `stretch` with it, about √2 without.
double median_aspect(const test::LabelledMesh& s, int patch) {
  std::vector<double> r;
  for (std::size_t f = 0; f < s.mesh.num_faces(); ++f) {
    if (s.patch[f] != patch) continue;
    const auto& t = s.mesh.triangles[f];
    double lo = 1e300, hi = 0;
    for (int k = 0; k < 3; ++k) {
      const double l = (s.mesh.positions[t[k]] - s.mesh.positions[t[(k + 1) % 3]]).norm();
      lo = std::min(lo, l);
      hi = std::max(hi, l);
    }
    r.push_back(hi / lo);
  }
  std::nth_element(r.begin(), r.begin() + r.size() / 2, r.end());
  return r[r.size() / 2];
}

TEST(CadParts, StretchMakesAnisotropicTriangles) {
  const auto iso = test::cone_frustum_with_caps(20, 0.6, 1.0, 24, 1);
  const auto aniso = test::cone_frustum_with_caps(20, 0.6, 1.0, 24, 5);
  const auto iso_c = test::cylinder_with_fillet(1.0, 0.3, 0.4, 0.6, 0.15, 20, 1);
  const auto aniso_c = test::cylinder_with_fillet(1.0, 0.3, 0.4, 0.6, 0.15, 20, 5);
  const int cone = 0, cylinder = 7;
  ASSERT_EQ(aniso.patch_type[cone], ProxyType::Cone);
  ASSERT_EQ(aniso_c.patch_type[cylinder], ProxyType::Cylinder);
  std::printf("[ aspect   ] cone %.2f -> %.2f, cylinder %.2f -> %.2f\n", median_aspect(iso, cone),
              median_aspect(aniso, cone), median_aspect(iso_c, cylinder), median_aspect(aniso_c, cylinder));
  EXPECT_LT(median_aspect(iso, cone), 2.0);
  EXPECT_LT(median_aspect(iso_c, cylinder), 2.0);
  EXPECT_NEAR(median_aspect(aniso, cone), 5.0, 1.0);
  EXPECT_NEAR(median_aspect(aniso_c, cylinder), 5.0, 1.0);
}

// The sphere caps are tangent to the cone: at each rim sample the normals
// of the two surfaces agree.
TEST(CadParts, FrustumCapsTangentToTheCone) {
  for (double angle : {10.0, 20.0, 35.0}) {
    const auto s = test::cone_frustum_with_caps(angle, 0.6, angle > 30 ? 0.6 : 1.0, 24, 1);
    double worst = 0;
    int seam = 0;
    for (const Vector3d& v : s.mesh.positions) {
      const double dc = std::abs(signed_distance(s.patch_proxy[0], v));
      for (int cap : {1, 2})
        if (dc < 1e-12 && std::abs(signed_distance(s.patch_proxy[cap], v)) < 1e-12) {
          ++seam;
          worst = std::max(worst, (normal_at(s.patch_proxy[0], v) - normal_at(s.patch_proxy[cap], v)).norm());
        }
    }
    EXPECT_GT(seam, 12) << angle;
    EXPECT_LT(worst, 1e-12) << angle;
  }
}

// FNV-1a of positions, triangles and labels, as the existing shapes made
// them before patch_proxy was added: other tests hold golden values on them.
std::uint64_t fingerprint(const test::LabelledMesh& s) {
  std::uint64_t h = 1469598103934665603ull;
  auto eat = [&](const void* data, std::size_t n) {
    const auto* bytes = static_cast<const unsigned char*>(data);
    for (std::size_t i = 0; i < n; ++i) h = (h ^ bytes[i]) * 1099511628211ull;
  };
  for (const auto& p : s.mesh.positions) eat(p.data(), 3 * sizeof(double));
  for (const auto& t : s.mesh.triangles) eat(t.data(), 3 * sizeof(int));
  for (int p : s.patch) eat(&p, sizeof(int));
  return h;
}

TEST(CadShapes, ExistingShapesUnchanged) {
  EXPECT_EQ(fingerprint(test::rounded_box(2.0, 1.5, 1.0, 0.25)), 0xa6b224966933882bull);
  EXPECT_EQ(fingerprint(test::rounded_box(1.0, 0.8, 0.6, 0.15, 14)), 0x0b0386767e1ccf0bull);
  EXPECT_EQ(fingerprint(test::rounded_box(1.0, 0.8, 0.6, 0.15, 60)), 0x508b4052d1bc0e43ull);
  EXPECT_EQ(fingerprint(test::capped_cylinder(0.5, 1.5)), 0x3b7771f914e653b5ull);
  EXPECT_EQ(fingerprint(test::capped_cylinder(0.5, 1.0, 20)), 0x2bf7a5990b2b0ea2ull);
  EXPECT_EQ(fingerprint(test::capped_cylinder(0.5, 1.0, 24)), 0x4d1b0d40ddee44c4ull);
  EXPECT_EQ(fingerprint(test::filleted_boss()), 0xc1fae3ddcba07d05ull);
  EXPECT_EQ(fingerprint(test::filleted_boss(1.2, 0.25, 0.35, 0.5, 0.1, 16)), 0xedbe0afb4899573dull);
  EXPECT_EQ(fingerprint(test::ball_ended_rod(0.3, 2.0)), 0x6bee3248d7439febull);
  EXPECT_EQ(fingerprint(test::ball_ended_rod(0.5, 1, 12)), 0x0861c6f0f745211full);
}

}  // namespace
