// Seeding a Lloyd iteration (choose_seeds, then flood): every proxy gets a
// seed of its own input polygon, so no region comes out empty, even when a
// polygon's triangles were split between two regions or a region lost all
// its faces.
#include <gtest/gtest.h>

#include <set>

#include "hvsa/approximate.h"
#include "proxies/plane.h"
#include "vsa/flooding.h"
#include "vsa/vsa_state.h"

namespace {

using hvsa::Mesh;

// A flat n × 1 strip of unit quads, each cut into two triangles (one input
// polygon per quad).
Mesh quad_strip(int n) {
  Mesh m;
  for (int i = 0; i <= n; ++i) {
    m.positions.emplace_back(i, 0, 0);
    m.positions.emplace_back(i, 1, 0);
  }
  for (int i = 0; i < n; ++i) {
    const int a = 2 * i, b = 2 * i + 2, c = 2 * i + 3, d = 2 * i + 1;
    m.triangles.push_back({a, b, c});
    m.triangles.push_back({a, c, d});
    m.source_face.push_back(i);
    m.source_face.push_back(i);
  }
  m.input_face_count = n;
  return m;
}

hvsa::detail::VsaState state_for(const Mesh& mesh, int k) {
  hvsa::Options o;
  o.proxies = k;
  hvsa::detail::VsaState s;
  hvsa::detail::initialize(s, mesh, o);
  // All proxies the strip's plane: every face has error 0 against each, so
  // each region's best face is its first, the tie that puts seeds together.
  for (int i = 0; i < k; ++i) s.proxies.push_back({hvsa::plane_through_face(s.faces, 0), false});
  return s;
}

void expect_every_region_floods(hvsa::detail::VsaState& s, const std::vector<int>& forced) {
  const int k = s.num_proxies();
  hvsa::detail::choose_seeds(s, forced);
  std::set<int> seed_polygons;
  for (int i = 0; i < k; ++i) {
    ASSERT_GE(s.seeds[i], 0) << "proxy " << i << " has no seed";
    EXPECT_TRUE(seed_polygons.insert(s.polygon[s.seeds[i]]).second)
        << "proxy " << i << " seeded in polygon " << s.polygon[s.seeds[i]] << ", which holds another seed";
  }
  hvsa::detail::flood(s);
  std::vector<int> faces_of(k, 0);
  for (int f = 0; f < s.num_faces(); ++f) ++faces_of[s.label[f]];
  for (int i = 0; i < k; ++i) EXPECT_GT(faces_of[i], 0) << "region " << i << " is empty after flooding";
  for (int f = 0; f < s.num_faces(); ++f)
    for (int u : s.siblings(f)) EXPECT_EQ(s.label[u], s.label[f]) << "polygon " << s.polygon[f] << " is cut";
}

TEST(ChooseSeeds, APolygonSplitBetweenTwoRegionsSeedsOnlyOneOfThem) {
  // Quad 0's triangles in regions 0 and 1 (as a split by triangles left
  // them): both regions' best face is in quad 0, and flooding gives the
  // quad to the first seed, so region 1 used to come out empty.
  const Mesh mesh = quad_strip(6);
  auto s = state_for(mesh, 3);
  s.label = {0, 1, 1, 1, 1, 1, 2, 2, 2, 2, 2, 2};
  expect_every_region_floods(s, {});
}

TEST(ChooseSeeds, TwoForcedSeedsInOnePolygonAreBothPlaced) {
  const Mesh mesh = quad_strip(6);
  auto s = state_for(mesh, 3);
  s.label = {0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0};
  expect_every_region_floods(s, {-1, 4, 5});  // faces 4 and 5: quad 2
}

TEST(ChooseSeeds, ARegionWithoutFacesIsSeededInAFreePolygon) {
  const Mesh mesh = quad_strip(6);
  auto s = state_for(mesh, 3);
  s.label = {0, 0, 0, 0, 0, 0, 1, 1, 1, 1, 1, 1};  // region 2 holds nothing
  expect_every_region_floods(s, {});
}

}  // namespace
