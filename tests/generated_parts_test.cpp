// The cones-and-tori goals on generated parts with ground truth, checked by
// running the engine (labelled slow: the sanitizer build leaves it out, it
// exercises no code the fast tests do not):
//  - the ten parts of the generator (support/cad_generator.h), all five types
//    in each, at k = the number of patches with every type allowed: type
//    accuracy >= 98 % and >= 95 % of the patches recovered, under each metric;
//  - the parts with chamfers, countersinks and a torus fillet
//    (support/cad_parts.h) from six random seedings (seeds 0 to 5): every
//    patch recovered with its parameters (every type's: planes, spheres,
//    cylinders, cones, tori) within 1e-9 of the diagonal and 1e-9 rad, and
//    with Gaussian noise along the normals of σ = 1 % of the smallest
//    radius, within 2 % for radii and 1° for angles. (Before the final
//    proxies were polished by distance, the L2,1 cones were off by ~1e-3.)
// Definitions in support/ground_truth.h. bench/generated_parts prints the
// same figures per part, beside CGAL's Efficient RANSAC.
#include <gtest/gtest.h>

#include <cmath>
#include <functional>
#include <limits>
#include <string>
#include <vector>

#include <Eigen/Geometry>

#include "hvsa/approximate.h"
#include "support/cad_generator.h"
#include "support/cad_parts.h"
#include "support/ground_truth.h"
#include "support/shapes.h"

using namespace hvsa;

namespace {

struct Outcome {
  test::TruthScore score;
  Result result;
};

Outcome run(const test::LabelledMesh& part, Metric metric, Seeding seeding, std::uint64_t seed) {
  Options o;
  o.proxies = part.num_patches();
  o.metric = metric;
  o.seeding = seeding;
  o.seed = seed;
  o.primitives = Primitives::all();
  Outcome out{{}, approximate(part.mesh, o)};
  std::vector<std::optional<ProxyType>> type;
  for (const auto& g : out.result.regions) type.push_back(type_of(g.proxy));
  out.score = test::score_against_truth(face_areas(part.mesh), part.patch, part.patch_type, out.result.labels, type);
  return out;
}

double diagonal(const Mesh& m) {
  Eigen::AlignedBox3d box;
  for (const auto& p : m.positions) box.extend(p);
  return box.diagonal().norm();
}

// The tolerances on the parameters of a recovered patch.
struct Tolerance {
  double length;  ///< positions and radii, times the diagonal
  double angle;   ///< radians
  double radius;  ///< relative, of every radius
};
// Exact data (vertices on the true surfaces): 1e-9 of the diagonal, 1e-9 rad.
constexpr Tolerance kExact{1e-9, 1e-9, std::numeric_limits<double>::infinity()};
// 1 % noise: radii within 2 %, angles within 1°.
constexpr Tolerance kNoisy{std::numeric_limits<double>::infinity(), M_PI / 180, 0.02};
// The ten generated parts (tessellated exactly, but at k = the number of
// patches a region may hold a stray row of faces): half-angles within 0.5°
// (the ABC chamfer goal), radii within 2 %.
constexpr Tolerance kGenerated{std::numeric_limits<double>::infinity(), 0.5 * M_PI / 180, 0.02};

// Parameters of every recovered patch (every type but blends) against the
// truth.
void expect_parameters(const test::LabelledMesh& part, const Outcome& o, const std::string& what,
                       const Tolerance& tol) {
  const double diag = diagonal(part.mesh);
  for (int p = 0; p < part.num_patches(); ++p) {
    if (!o.score.patch_recovered[p]) continue;
    const Proxy& got = o.result.regions[o.score.match[p]].proxy;
    const test::ParameterError e = test::parameter_error(got, part.patch_proxy[p]);
    const std::string where = what + " patch " + std::to_string(p) + " (" + std::string(type_name(got)) + ")";
    // A tolerance the case does not set (infinite) is not checked.
    if (std::isfinite(tol.length)) EXPECT_LE(e.length, tol.length * diag) << where << ": position or length";
    if (std::isfinite(tol.angle)) EXPECT_LE(e.angle, tol.angle) << where << ": angle";
    if (std::isfinite(tol.radius)) EXPECT_LE(e.radius, tol.radius) << where << ": relative radius";
  }
}

class GeneratedParts : public ::testing::TestWithParam<Metric> {};

TEST_P(GeneratedParts, TenPartsTypedAndRecovered) {
  const Metric metric = GetParam();
  double accuracy = 0;
  int recovered = 0, patches = 0;
  for (std::uint64_t i = 0; i < 10; ++i) {
    const test::LabelledMesh part = test::random_cad_part(i);
    const Outcome o = run(part, metric, Seeding::Hierarchical, 0);
    accuracy += o.score.type_accuracy / 10;
    recovered += o.score.recovered;
    patches += o.score.patches;
    expect_parameters(part, o, part.name, kGenerated);
    std::printf("[ generated ] %s %s: %d patches, type accuracy %.1f %%, %d recovered\n", part.name.c_str(),
                metric == Metric::L21 ? "L2,1" : "L2", part.num_patches(), 100 * o.score.type_accuracy,
                o.score.recovered);
  }
  EXPECT_GE(accuracy, 0.98);
  EXPECT_GE(recovered, 0.95 * patches) << recovered << " of " << patches << " patches recovered";
}

INSTANTIATE_TEST_SUITE_P(BothMetrics, GeneratedParts, ::testing::Values(Metric::L21, Metric::L2),
                         [](const auto& p) { return p.param == Metric::L21 ? "L21" : "L2"; });

struct SeededCase {
  std::string name;
  std::function<test::LabelledMesh()> make;
  Metric metric;
};

std::vector<SeededCase> seeded_cases() {
  const std::vector<std::pair<std::string, std::function<test::LabelledMesh()>>> parts = {
      {"chamfered_box_30", [] { return test::chamfered_box(30); }},
      {"chamfered_box_45", [] { return test::chamfered_box(45); }},
      {"chamfered_box_60", [] { return test::chamfered_box(60); }},
      {"countersunk_plate_82", [] { return test::countersunk_plate(82); }},
      {"countersunk_plate_90", [] { return test::countersunk_plate(90); }},
      {"cylinder_with_fillet", [] { return test::cylinder_with_fillet(); }},
      {"cone_frustum_with_caps", [] { return test::cone_frustum_with_caps(); }},
  };
  std::vector<SeededCase> out;
  for (const auto& [name, make] : parts)
    for (Metric m : {Metric::L21, Metric::L2}) out.push_back({name, make, m});
  return out;
}

class SeededCadPart : public ::testing::TestWithParam<SeededCase> {};

// Every patch of `part` recovered, with its parameters within `tol`, from
// random seedings 0 to 5.
void expect_recovered_from_six_seedings(const test::LabelledMesh& part, const SeededCase& c,
                                        const std::string& label, const Tolerance& tol) {
  for (std::uint64_t seed = 0; seed <= 5; ++seed) {
    const Outcome o = run(part, c.metric, Seeding::Random, seed);
    const std::string what = label + " seed " + std::to_string(seed);
    EXPECT_EQ(o.score.recovered, o.score.patches)
        << what << ": type accuracy " << 100 * o.score.type_accuracy << " %";
    expect_parameters(part, o, what, tol);
  }
}

TEST_P(SeededCadPart, EveryPatchRecoveredFromSixRandomSeedings) {
  const SeededCase& c = GetParam();
  expect_recovered_from_six_seedings(c.make(), c, c.name, kExact);
}

// The same parts with Gaussian noise along the vertex normals, of σ = 1 % of
// their smallest radius: every patch recovered, radii within 2 %, angles
// within 1°, from the same six seedings.
TEST_P(SeededCadPart, EveryPatchRecoveredWithOnePercentNoise) {
  const SeededCase& c = GetParam();
  test::LabelledMesh part = c.make();
  double smallest = std::numeric_limits<double>::infinity();
  for (double r : part.patch_radius)
    if (r > 0) smallest = std::min(smallest, r);
  ASSERT_TRUE(std::isfinite(smallest)) << c.name << " has no radius";
  part.mesh = test::with_normal_noise(part.mesh, 0.01 * smallest, 7);
  expect_recovered_from_six_seedings(part, c, c.name + " with noise,", kNoisy);
}

INSTANTIATE_TEST_SUITE_P(Cad, SeededCadPart, ::testing::ValuesIn(seeded_cases()), [](const auto& p) {
  return p.param.name + (p.param.metric == Metric::L21 ? "_L21" : "_L2");
});

}  // namespace
