// Structure recovery on CAD-like shapes with known patches (the paper's claim,
// Wu & Kobbelt 2005 §5): with k = the number of analytic patches, the hybrid
// partition should find each patch as one region of the right type. Measured
// as the share of the area whose face lies in the region matched to its patch
// (best one-to-one matching by area) AND whose region has the patch's type.
//
// The generated meshes are written (OFF + one patch id per face) to
// $HVSA_TEST_OUTPUT, or to gtest's temporary directory, together with the
// labels each run found (<shape>.<metric>.result.txt).
#include <gtest/gtest.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <functional>
#include <limits>
#include <map>
#include <numeric>
#include <optional>
#include <sstream>
#include <string>
#include <vector>

#include "hvsa/approximate.h"
#include "mesh/curvature.h"
#include "mesh/face_data.h"
#include "proxies/plane.h"
#include "proxies/sphere.h"
#include "proxies/cylinder.h"
#include "proxies/blend.h"
#include "proxies/cone.h"
#include "proxies/metric.h"
#include "proxies/torus.h"
#include "support/cad_parts.h"
#include "support/cad_shapes.h"
#include "support/ground_truth.h"
#include "support/partition_invariants.h"

using namespace hvsa;
using test::LabelledMesh;
using Eigen::Vector3d;

namespace {

std::string output_dir() {
  const char* env = std::getenv("HVSA_TEST_OUTPUT");
  std::string dir = env && *env ? std::string(env) : ::testing::TempDir();
  while (dir.size() > 1 && dir.back() == '/') dir.pop_back();
  return dir;
}

struct ShapeSpec {
  const char* name;
  int patches;
  std::function<LabelledMesh()> make;
};

const std::vector<ShapeSpec>& specs() {
  static const std::vector<ShapeSpec> all = {
      {"rounded_box", 26, [] { return test::rounded_box(2.0, 1.5, 1.0, 0.25); }},
      {"capped_cylinder", 3, [] { return test::capped_cylinder(0.5, 1.5); }},
      {"filleted_boss", 9, [] { return test::filleted_boss(); }},
      {"ball_ended_rod", 3, [] { return test::ball_ended_rod(0.3, 2.0); }},
      // Cones and tori (cad_parts.h).
      {"chamfered_box", 9, [] { return test::chamfered_box(); }},
      {"countersunk_plate", 10, [] { return test::countersunk_plate(); }},
      {"cylinder_with_fillet", 9, [] { return test::cylinder_with_fillet(); }},
      {"cone_frustum_with_caps", 3, [] { return test::cone_frustum_with_caps(); }},
  };
  return all;
}

// Each shape once per process; written out when first made.
const LabelledMesh& shape(const std::string& name) {
  static std::map<std::string, LabelledMesh> cache;
  auto it = cache.find(name);
  if (it != cache.end()) return it->second;
  for (const auto& s : specs())
    if (name == s.name) {
      LabelledMesh m = s.make();
      const std::string dir = output_dir();
      test::write_labelled(m, dir);
      std::printf("[ shapes   ] %s: %zu faces, %d patches, written to %s/%s.off\n", name.c_str(),
                  m.mesh.num_faces(), m.num_patches(), dir.c_str(), name.c_str());
      return cache.emplace(name, std::move(m)).first->second;
    }
  throw std::runtime_error("unknown shape " + name);
}

double signed_volume(const Mesh& m) {
  double v = 0;
  for (const auto& t : m.triangles)
    v += m.positions[t[0]].dot(m.positions[t[1]].cross(m.positions[t[2]])) / 6.0;
  return v;
}

// L2,1 energy of the faces against a proxy, N flipped by the majority of the
// area as the engine does for curved types.
double l21_energy(const FaceData& d, const std::vector<int>& faces, const Proxy& proxy) {
  bool flip = false;
  if (type_of(proxy) != ProxyType::Plane) {
    double agree = 0;
    for (int f : faces)
      agree += d.area[f] * (d.normal[f].dot(normal_at(proxy, d.barycenter[f])) >= 0 ? 1 : -1);
    flip = agree < 0;
  }
  double e = 0;
  for (int f : faces) e += l21_error(proxy, d.normal[f], d.barycenter[f], d.area[f], flip);
  return e;
}

double radius_of(const Proxy& p) {
  switch (type_of(p)) {
    case ProxyType::Sphere: return std::get<Sphere>(p).radius;
    case ProxyType::Cylinder: return std::get<Cylinder>(p).radius;
    case ProxyType::Torus: return std::get<Torus>(p).minor_radius;
    case ProxyType::Blend: return std::get<Blend>(p).radius;
    default: return 0;
  }
}

// Every type fitted to a face set with the public fits, and both energies:
// what the engine's type choice was up against. "quick" is without the
// Levenberg-Marquardt / Gauss-Newton refinement, as the engine ranks the
// candidates; "refined" is the fit with default options.
std::string competing_fits(const FaceData& d, const std::vector<Vector3d>& least,
                           const std::vector<int>& faces) {
  std::ostringstream out;
  char buf[200];
  const PlaneMoments m = plane_moments(d, faces);
  auto line = [&](const char* what, const std::optional<Proxy>& p) {
    if (!p) {
      std::snprintf(buf, sizeof buf, "        %-17s (no fit)\n", what);
    } else {
      std::snprintf(buf, sizeof buf, "        %-17s L2 %.3e  L2,1 %.3e  r %.4f\n", what,
                    l2_energy(d, faces, *p), l21_energy(d, faces, *p), radius_of(*p));
    }
    out << buf;
  };
  auto some = [](const auto& fit) { return fit ? std::optional<Proxy>(*fit) : std::nullopt; };
  line("plane (L2 fit)", Proxy(fit_plane_l2(m)));
  line("plane (L2,1 fit)", Proxy(fit_plane_l21(m)));
  FitOptions quick;
  quick.refine = false;
  for (const FitOptions& o : {quick, FitOptions{}}) {
    const std::string tag = o.refine ? " refined" : " quick";
    line(("sphere" + tag).c_str(), some(fit_sphere(d, faces, o)));
    line(("cylinder" + tag).c_str(), some(fit_cylinder(d, faces, least, o)));
    line(("cone" + tag).c_str(), some(fit_cone(d, faces, o)));
    line(("torus" + tag).c_str(), some(fit_torus(d, faces, o)));
    line(("blend" + tag).c_str(), some(fit_blend(d, faces, o)));
  }
  return out.str();
}

// The least energy under `metric` that any public fit (plane, sphere,
// cylinder, blend; quick or refined) reaches on a face set, and its type.
std::pair<double, ProxyType> best_fit(const FaceData& d, const std::vector<Vector3d>& least,
                                      const std::vector<int>& faces, Metric metric) {
  auto energy = [&](const Proxy& p) {
    return metric == Metric::L2 ? l2_energy(d, faces, p) : l21_energy(d, faces, p);
  };
  const PlaneMoments m = plane_moments(d, faces);
  std::pair<double, ProxyType> best{energy(metric == Metric::L2 ? fit_plane_l2(m) : fit_plane_l21(m)),
                                    ProxyType::Plane};
  auto consider = [&](const auto& fit) {
    if (!fit) return;
    const double e = energy(*fit);
    if (e < best.first) best = {e, type_of(Proxy(*fit))};
  };
  FitOptions quick;
  quick.refine = false;
  for (const FitOptions& o : {quick, FitOptions{}}) {
    consider(fit_sphere(d, faces, o));
    consider(fit_cylinder(d, faces, least, o));
    consider(fit_cone(d, faces, o));
    consider(fit_torus(d, faces, o));
    consider(fit_blend(d, faces, o));
  }
  return best;
}

class ShapeMesh : public ::testing::TestWithParam<std::string> {};

// The generators themselves: closed, oriented, watertight, on their surfaces.
TEST_P(ShapeMesh, IsAClosedOrientedLabelledSurface) {
  const LabelledMesh& s = shape(GetParam());
  const Mesh& m = s.mesh;
  int expected_patches = 0;
  for (const auto& spec : specs())
    if (GetParam() == spec.name) expected_patches = spec.patches;
  EXPECT_EQ(s.num_patches(), expected_patches);
  ASSERT_EQ(s.patch.size(), m.num_faces());
  ASSERT_EQ(int(s.patch_radius.size()), s.num_patches());
  ASSERT_EQ(int(s.patch_distance.size()), s.num_patches());
  EXPECT_GE(m.num_faces(), 5000u);
  EXPECT_LE(m.num_faces(), 15000u);

  // Each directed edge once and its reverse once: two faces per edge,
  // consistently oriented, no boundary.
  std::map<std::pair<int, int>, int> directed;
  for (const auto& t : m.triangles)
    for (int k = 0; k < 3; ++k) ++directed[{t[k], t[(k + 1) % 3]}];
  int bad = 0;
  for (const auto& [e, n] : directed) {
    const auto back = directed.find({e.second, e.first});
    if (n != 1 || back == directed.end() || back->second != 1) ++bad;
  }
  EXPECT_EQ(bad, 0) << "edges not shared by exactly two consistently oriented faces";
  // Genus 0: V − E + F = 2, every vertex used.
  std::vector<char> used(m.num_vertices(), 0);
  for (const auto& t : m.triangles)
    for (int v : t) used[v] = 1;
  EXPECT_EQ(std::count(used.begin(), used.end(), 0), 0) << "unreferenced vertices";
  const long euler = long(m.num_vertices()) - long(directed.size() / 2) + long(m.num_faces());
  EXPECT_EQ(euler, 2);

  // Vertices on their patch's analytic surface; every patch non-empty.
  std::vector<int> count(s.num_patches(), 0);
  double worst = 0;
  for (std::size_t f = 0; f < m.num_faces(); ++f) {
    ASSERT_GE(s.patch[f], 0);
    ASSERT_LT(s.patch[f], s.num_patches());
    ++count[s.patch[f]];
    for (int v : m.triangles[f]) worst = std::max(worst, s.patch_distance[s.patch[f]](m.positions[v]));
  }
  EXPECT_LT(worst, 1e-12);
  for (int p = 0; p < s.num_patches(); ++p) EXPECT_GT(count[p], 0) << "patch " << p;

  // Outward orientation and the analytic area and volume.
  const FaceData d = compute_face_data(m);
  const double area = std::accumulate(d.area.begin(), d.area.end(), 0.0);
  EXPECT_NEAR(area, s.exact_area, 0.01 * s.exact_area);
  EXPECT_NEAR(signed_volume(m), s.exact_volume, 0.01 * s.exact_volume);

  // Roughly uniform triangles.
  const auto [lo, hi] = std::minmax_element(d.area.begin(), d.area.end());
  double min_angle = M_PI;
  for (const auto& t : m.triangles)
    for (int k = 0; k < 3; ++k) {
      const Vector3d a = m.positions[t[(k + 1) % 3]] - m.positions[t[k]];
      const Vector3d b = m.positions[t[(k + 2) % 3]] - m.positions[t[k]];
      min_angle = std::min(min_angle, std::acos(std::clamp(a.normalized().dot(b.normalized()), -1.0, 1.0)));
    }
  std::printf("[ shapes   ] %s: %zu faces, %zu vertices, face area max/min %.2f, min angle %.1f deg\n",
              s.name.c_str(), m.num_faces(), m.num_vertices(), *hi / *lo, min_angle * 180 / M_PI);
  EXPECT_LT(*hi / *lo, 12.0);
  EXPECT_GT(min_angle * 180 / M_PI, 15.0);
}

INSTANTIATE_TEST_SUITE_P(Cad, ShapeMesh,
                         ::testing::Values("rounded_box", "capped_cylinder", "filleted_boss",
                                           "ball_ended_rod"),
                         [](const auto& p) { return p.param; });

struct RecoveryCase {
  std::string shape;
  Metric metric;
};

void PrintTo(const RecoveryCase& c, std::ostream* os) {
  *os << c.shape << (c.metric == Metric::L21 ? " L2,1" : " L2");
}

class StructureRecovery : public ::testing::TestWithParam<RecoveryCase> {};

TEST_P(StructureRecovery, PatchesFoundWithTheirTypes) {
  const RecoveryCase c = GetParam();
  const LabelledMesh& s = shape(c.shape);
  const Mesh& mesh = s.mesh;
  const int k = s.num_patches();
  const char* metric_name = c.metric == Metric::L21 ? "L21" : "L2";

  Options o;
  o.proxies = k;
  o.metric = c.metric;
  // Cones and tori are opt-in: allowed where the shape has them.
  for (ProxyType t : s.patch_type)
    if (t == ProxyType::Cone || t == ProxyType::Torus) o.primitives = Primitives::all();
  const auto t0 = std::chrono::steady_clock::now();
  const Result r = approximate(mesh, o);
  const double seconds =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();

  test::expect_partition_invariants(mesh, r, o);
  if (::testing::Test::HasFatalFailure()) return;
  {
    std::ofstream out(output_dir() + "/" + c.shape + "." + metric_name + ".result.txt");
    for (int l : r.labels) out << l << '\n';
  }

  // Overlap areas patch × region, padded to a square matrix.
  const FaceData d = compute_face_data(mesh);
  const int nr = static_cast<int>(r.regions.size()), n = std::max(k, nr);
  std::vector<std::vector<double>> overlap(n, std::vector<double>(n, 0.0));
  std::vector<double> patch_area(k, 0.0);
  double total = 0;
  for (std::size_t f = 0; f < mesh.num_faces(); ++f) {
    overlap[s.patch[f]][r.labels[f]] += d.area[f];
    patch_area[s.patch[f]] += d.area[f];
    total += d.area[f];
  }
  const std::vector<int> match = test::max_weight_matching(overlap);
  double recovered = 0, matched = 0;
  for (int p = 0; p < k; ++p) {
    const int g = match[p];
    if (g < 0 || g >= nr) continue;
    matched += overlap[p][g];
    if (type_of(r.regions[g].proxy) == s.patch_type[p]) recovered += overlap[p][g];
  }
  const double fraction = recovered / total;

  // The ground-truth partition's energy, each patch with its best public fit:
  // a result above it is a local minimum of the engine, one below it means the
  // metric prefers another partition.
  std::vector<Vector3d> least;
  for (const auto& v : curvature_tensor(mesh, o.curvature_rings))
    least.push_back(v.valid ? v.dir_least : Vector3d::Zero());
  std::vector<std::vector<int>> patch_faces(k);
  for (std::size_t f = 0; f < mesh.num_faces(); ++f) patch_faces[s.patch[f]].push_back(int(f));
  double truth_energy = 0;
  std::ostringstream truth_types;
  for (int p = 0; p < k; ++p) {
    const auto [e, type] = best_fit(d, least, patch_faces[p], c.metric);
    truth_energy += e;
    if (type != s.patch_type[p])
      truth_types << " patch " << p << " (" << type_name(s.patch_type[p]) << ") is fitted best by a "
                  << type_name(type) << ";";
  }

  // Per patch: what it was matched to; problems listed in detail.
  std::ostringstream problems;
  int mistyped = 0, poorly_covered = 0;
  for (int p = 0; p < k; ++p) {
    const int g = match[p];
    const bool real = g >= 0 && g < nr;
    const ProxyType got = real ? type_of(r.regions[g].proxy) : ProxyType::Plane;
    const double coverage = real ? overlap[p][g] / patch_area[p] : 0.0;
    const double purity = real && r.regions[g].area > 0 ? overlap[p][g] / r.regions[g].area : 0.0;
    const bool typed = real && got == s.patch_type[p];
    // Radius of a matched curved patch found (nearly) whole, with its type.
    if (typed && coverage >= 0.9 &&
        (s.patch_type[p] == ProxyType::Sphere || s.patch_type[p] == ProxyType::Cylinder)) {
      const double fitted = radius_of(r.regions[g].proxy);
      EXPECT_NEAR(fitted, s.patch_radius[p], 0.02 * s.patch_radius[p])
          << c.shape << " " << metric_name << ": patch " << p << " (" << type_name(s.patch_type[p])
          << ") fitted radius";
    }
    // A cone found whole: its half-angle within 0.5° (the ABC chamfer goal),
    // its axis within 1°; a torus: both radii within 2 %.
    if (typed && coverage >= 0.9 && s.patch_type[p] == ProxyType::Cone) {
      const Cone& got_cone = std::get<Cone>(r.regions[g].proxy);
      const Cone& true_cone = std::get<Cone>(s.patch_proxy[p]);
      EXPECT_NEAR(got_cone.half_angle, true_cone.half_angle, 0.5 * M_PI / 180)
          << c.shape << " " << metric_name << ": patch " << p << " cone half-angle";
      EXPECT_GT(std::abs(got_cone.axis.dot(true_cone.axis)), std::cos(M_PI / 180))
          << c.shape << " " << metric_name << ": patch " << p << " cone axis";
    }
    if (typed && coverage >= 0.9 && s.patch_type[p] == ProxyType::Torus) {
      const Torus& got_torus = std::get<Torus>(r.regions[g].proxy);
      const Torus& true_torus = std::get<Torus>(s.patch_proxy[p]);
      EXPECT_NEAR(got_torus.major_radius, true_torus.major_radius, 0.02 * true_torus.major_radius)
          << c.shape << " " << metric_name << ": patch " << p << " torus major radius";
      EXPECT_NEAR(got_torus.minor_radius, true_torus.minor_radius, 0.02 * true_torus.minor_radius)
          << c.shape << " " << metric_name << ": patch " << p << " torus minor radius";
    }
    if (typed && coverage >= 0.9 && purity >= 0.9) continue;
    mistyped += !typed;
    poorly_covered += coverage < 0.9 || purity < 0.9;
    char buf[240];
    std::snprintf(buf, sizeof buf,
                  "    patch %2d %-8s area %.4f -> region %2d %-8s covers %5.1f%% of the patch, "
                  "%5.1f%% of the region is the patch, r %.4f (true %.4f)\n",
                  p, std::string(type_name(s.patch_type[p])).c_str(), patch_area[p], g,
                  real ? std::string(type_name(got)).c_str() : "-", 100 * coverage, 100 * purity,
                  real ? radius_of(r.regions[g].proxy) : 0.0, s.patch_radius[p]);
    problems << buf;
    // The fits competing for it, on the true patch and on the region found.
    std::vector<int> region_faces;
    if (real) region_faces = r.regions[g].faces;
    problems << "      fits on the true patch (" << patch_faces[p].size() << " faces):\n"
             << competing_fits(d, least, patch_faces[p]);
    if (real)
      problems << "      fits on the region found (" << region_faces.size() << " faces, region energy "
               << r.regions[g].energy << "):\n"
               << competing_fits(d, least, region_faces);
  }
  std::map<std::string, int> types;
  for (const auto& g : r.regions) ++types[std::string(type_name(g.proxy))];
  std::ostringstream type_list;
  for (const auto& [name, count] : types) type_list << count << " " << name << " ";

  std::printf("[ recovery ] %s %s: %zu faces, k %d, recovered %.2f%% (matched by area %.2f%%), "
              "%d patches mis-typed, %d poorly covered; regions: %s; energy %.4e, %d iterations, "
              "%d teleports, %.2f s\n",
              c.shape.c_str(), metric_name, mesh.num_faces(), k, 100 * fraction, 100 * matched / total,
              mistyped, poorly_covered, type_list.str().c_str(), r.energy, r.iterations, r.teleports,
              seconds);
  std::printf("[ recovery ]    energy of the ground-truth partition with the best public fits %.4e "
              "(result / truth = %.3g)%s\n",
              truth_energy, truth_energy > 0 ? r.energy / truth_energy : 0.0, truth_types.str().c_str());
  for (const auto& ph : r.phases)
    std::printf("[ recovery ]    phase %-18s %3d iterations, %d teleports, energy %.4e, %.2f s\n",
                ph.name.c_str(), ph.iterations, ph.teleports, ph.energy, ph.seconds);
  if (!problems.str().empty()) std::printf("%s", problems.str().c_str());
  RecordProperty("recovered_percent", std::to_string(100 * fraction));
  RecordProperty("seconds", std::to_string(seconds));

  // The requirement: 95 % of the area in the right region with the right type.
  // Not relaxed per shape: a shape that misses it is a defect of the library
  // (see the printed per-patch fits), not of the test.
  //
  // KNOWN FAILURES at ac00acb (default Options), all but the last local
  // minima: the result's energy is far above the ground-truth partition's.
  //  - rounded_box L2 (78 %): teleports judged after teleport_iterations = 4
  //    Lloyd steps are all rejected; with 10 it finds the exact partition.
  //  - capped_cylinder L2 (34 %): the hybrid phase starts from three planar
  //    sectors and needs 4 steps without a new best before the energy drops;
  //    patience = 2 stops first (patience 6 finds the exact partition).
  //  - ball_ended_rod L2,1 (87 %): stops on a plateau (relative gain < 1e-4
  //    for a step) with one hemisphere inside the cylinder's region and a
  //    plane on one facet column; tolerance 1e-6 finds the true partition.
  //  - ball_ended_rod L2 (9 %): two blends whose control polygons fold back
  //    at the ends (so each tube ends in a ball) cover cylinder + caps.
  //  - filleted_boss L2 (94.3 %, until the blend was refined whenever its
  //    unrefined fit lost by less than a factor 10): the fillet ring was
  //    typed sphere, as the crude unrefined blend lost the ranking to a
  //    sphere that the refined blend beats.
  EXPECT_GE(fraction, 0.95) << c.shape << " with " << metric_name << ": " << mistyped
                            << " patches mis-typed, " << poorly_covered << " poorly covered";
}

// With cones and tori allowed, two local minima were left out here until
// teleports split the worst region (teleport.cpp, split_for_freed) and could
// re-split it with a neighbour: countersunk_plate L2,1 (94.0 %, a torus over
// each bore and the inner 73 % of its countersink) and cone_frustum_with_caps
// L2 (76.9 %, two cones over the rod and a cap).
std::vector<RecoveryCase> recovery_cases() {
  std::vector<RecoveryCase> cases;
  for (const char* name : {"rounded_box", "capped_cylinder", "filleted_boss", "ball_ended_rod", "chamfered_box",
                           "countersunk_plate", "cylinder_with_fillet", "cone_frustum_with_caps"})
    for (Metric m : {Metric::L21, Metric::L2}) {
      cases.push_back({name, m});
    }
  return cases;
}

INSTANTIATE_TEST_SUITE_P(Cad, StructureRecovery, ::testing::ValuesIn(recovery_cases()),
                         [](const auto& p) {
                           return p.param.shape +
                                  (p.param.metric == Metric::L21 ? "_L21" : "_L2");
                         });

}  // namespace
