// Golden summaries of the hybrid engine on three CGAL meshes: the number of
// regions of each proxy type, and the energy at most 1.01x the value measured
// when the summary was recorded. A change of the engine that moves them is
// either an improvement (lower energy: re-measure and update the table) or a
// regression (this test fails).
//
// Measured at a6f5732 (Release, GCC, the defaults of Options but k and the
// metric; 1.0, 1.6 and 2.5 s), and again when Options::type_margin came in
// (0.1: a type must fit 10 % better than a simpler type it generalises).
// That moved mech-holes-shark from 0.0713 to 0.0869 and cheese from 1.070e-6
// to 1.088e-6 at the default seeds; both are chaotic in the seeds: over 5
// random seedings the shark's mean energy is 0.0797 with the margin against
// 0.0799 without (spread 0.074-0.087), so the margin does not cost energy,
// the default seeds were lucky before. Fandisk is unchanged. Again when a
// teleport beyond the planar phase split the worst region in two before
// seeding the freed proxy (teleport.cpp, split_for_freed), with one re-split
// of the worst region after each kept teleport: fandisk 0.0006743 to
// 0.0006731, shark 0.0869 to 0.0674 (its mean over the same 5 random
// seedings 0.0763, it was 0.0797), cheese unchanged. Again when teleports
// beyond the planar phase were judged by a local re-convergence where the
// regions around them hold at most half the area (Engine::judging): fandisk
// 0.0006743 (within 1.01x), shark 0.0674 to 0.0684 at the default seeding
// but its mean over 5 random seedings (--seeding random --seed 1..5) 0.0760
// to 0.0754, cheese unchanged. Again when the final polish grew a blend
// from a cylinder where no torus may be (polish_region): the same
// partitions and energies; fandisk's three bands bent about distant axes
// and shark's ten bent cylinders are delivered as blends (fandisk's
// projection RMS 0.0351 to 0.0103 % of the diagonal). Re-measure with
//   build/release/tests/golden_test | grep golden:
// which prints one "golden:" line per case; the values are pasted below.
// Region counts are compared exactly (the engine is deterministic, also
// across thread counts: determinism_test); another compiler or libm may
// move a count, in which case re-measure here.
#include <gtest/gtest.h>

#include <array>
#include <iomanip>
#include <iostream>

#include "hvsa/approximate.h"
#include "hvsa/io.h"
#include "support/meshes.h"
#include "support/partition_invariants.h"

using namespace hvsa;

namespace {

struct Golden {
  const char* mesh;
  int k;
  Metric metric;
  std::array<int, 6> by_type;  // planes, spheres, cylinders, cones, tori, blends
  double energy;
};

void PrintTo(const Golden& g, std::ostream* os) { *os << g.mesh << " k " << g.k; }

class GoldenSummary : public ::testing::TestWithParam<Golden> {};

TEST_P(GoldenSummary, TypesAndEnergy) {
  const Golden g = GetParam();
  const std::string path = test::find_mesh(g.mesh);
  ASSERT_FALSE(path.empty()) << g.mesh << " not found in " << test::mesh_search_path();
  const Mesh m = read_mesh(path);
  Options o;
  o.proxies = g.k;
  o.metric = g.metric;
  const Result r = approximate(m, o);
  test::expect_partition_invariants(m, r, o);
  std::array<int, 6> by_type{};
  static_assert(std::tuple_size_v<decltype(by_type)> == std::variant_size_v<Proxy>);
  for (const auto& region : r.regions) ++by_type[static_cast<int>(type_of(region.proxy))];
  std::cout << "golden: " << g.mesh << " k " << g.k << " metric "
            << (g.metric == Metric::L21 ? "L21" : "L2") << " types {" << by_type[0] << ", "
            << by_type[1] << ", " << by_type[2] << ", " << by_type[3] << ", " << by_type[4] << ", "
            << by_type[5] << "} energy "
            << std::setprecision(10) << r.partition_energy << std::endl;
  EXPECT_EQ(by_type, g.by_type) << "regions by type: plane, sphere, cylinder, cone, torus, blend";
  // The engine's own energy (Result::partition_energy), before the final
  // polish by distance: what the golden values measured.
  EXPECT_LE(r.partition_energy, 1.01 * g.energy) << "energy above 1.01x the golden value";
}

INSTANTIATE_TEST_SUITE_P(
    CgalMeshes, GoldenSummary,
    ::testing::Values(Golden{"fandisk.off", 24, Metric::L21, {10, 2, 7, 0, 0, 5}, 0.0006731247076},
                      Golden{"mech-holes-shark.off", 30, Metric::L21, {1, 5, 14, 0, 0, 10}, 0.06840825618},
                      Golden{"cheese.off", 30, Metric::L2, {25, 3, 2, 0, 0, 0}, 1.087739295e-06}),
    [](const auto& param_info) {
      std::string n = param_info.param.mesh;
      n = n.substr(0, n.find('.'));
      for (char& ch : n)
        if (!std::isalnum(static_cast<unsigned char>(ch))) ch = '_';
      return n + "_k" + std::to_string(param_info.param.k);
    });

}  // namespace
