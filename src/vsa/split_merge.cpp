// Split and merge of regions (CGAL's VSA has them too): the moves by which
// the number of proxies changes after seeding (auto-k, approximate_to_tolerance).
#include "vsa/split_merge.h"

#include <algorithm>
#include <limits>
#include <stdexcept>
#include <string>

#include "vsa/flooding.h"
#include "vsa/region_fitting.h"
#include "vsa/regions.h"

namespace hvsa::detail {
namespace {

void require(bool ok, const std::string& what) {
  if (!ok) throw std::invalid_argument(what);
}

void check_region(const VsaState& s, int region, const char* call) {
  require(region >= 0 && region < s.num_proxies(), std::string("HybridVsa::") + call + ": region " +
                                                       std::to_string(region) + " does not exist (k = " +
                                                       std::to_string(s.num_proxies()) + ")");
}

// What a changed partition invalidates: the remembered failed teleports name
// region ids.
void forget_teleports(Engine& e) {
  e.rejected.clear();
  e.resplit_failed = false;
}

// Refit and evaluate; returns the energy change from `before`.
double refit(Engine& e, double before) {
  fit_proxies(e.s);
  evaluate_energy(e.s);
  forget_teleports(e);
  return e.s.energy - before;
}

}  // namespace

bool adjacent(const VsaState& s, int a, int b) {
  for (int f = 0; f < s.num_faces(); ++f)
    if (s.label[f] == a)
      for (int g : s.adjacency.of(f))
        if (s.label[g] == b) return true;
  return false;
}

double split_region(Engine& e, int region, int n) {
  VsaState& s = e.s;
  check_region(s, region, "split");
  const int k = s.num_proxies();
  const int polygons = polygons_per_region(s)[region];
  require(n >= 2 && n <= polygons, "HybridVsa::split: n = " + std::to_string(n) + " must be in 2 .. " +
                                       std::to_string(polygons) + " (the faces of region " +
                                       std::to_string(region) + ")");
  if (!s.face_error_valid) evaluate_energy(s);
  const double before = s.energy;
  std::vector<int> faces;
  for (int f = 0; f < s.num_faces(); ++f)
    if (s.label[f] == region) faces.push_back(f);
  const std::size_t m = faces.size();

  // Farthest-point start: each new part is fitted to a patch around the face
  // worst served by the parts so far (as split_for_freed does for two).
  std::vector<RegionProxy> part = {s.proxies[region]};
  std::vector<double> served(m);
  for (std::size_t j = 0; j < m; ++j) served[j] = s.face_error[faces[j]];
  const std::size_t want = std::max<std::size_t>(3, m / (4 * std::size_t(n)));
  for (int p = 1; p < n; ++p) {
    std::size_t worst = 0;
    for (std::size_t j = 1; j < m; ++j)
      if (served[j] > served[worst]) worst = j;
    const std::vector<int> near = grow_patch(s, faces[worst], want, [&](int g) { return s.label[g] == region; });
    part.push_back(fit_region(s, near, plane_moments(s.faces, near), false).proxy);
    for (std::size_t j = 0; j < m; ++j) served[j] = std::min(served[j], s.error(faces[j], part.back()));
    served[worst] = -1;  // a face never starts two parts
  }
  // A few rounds of 2-means within the region: faces to their least error,
  // parts refitted (an emptied part keeps its proxy).
  std::vector<int> owner(m, 0);
  auto assign = [&] {
    for (std::size_t j = 0; j < m; ++j) {
      double best = std::numeric_limits<double>::infinity();
      for (int p = 0; p < n; ++p) {
        const double err = s.error(faces[j], part[p]);
        if (err < best) best = err, owner[j] = p;
      }
    }
  };
  constexpr int kRounds = 3;
  for (int round = 0; round < kRounds; ++round) {
    assign();
    for (int p = 0; p < n; ++p) {
      std::vector<int> mine;
      for (std::size_t j = 0; j < m; ++j)
        if (owner[j] == p) mine.push_back(faces[j]);
      if (!mine.empty()) part[p] = fit_region(s, mine, plane_moments(s.faces, mine), false).proxy;
    }
  }
  assign();
  // Seeds: each part's face of least error density among its own, one input
  // polygon per seed; a part left without faces takes any unclaimed one.
  std::vector<int> seed(n, -1);
  std::vector<char> claimed(s.num_faces(), 0);
  auto claim = [&](int p, int f) {
    seed[p] = f;
    for (int u : s.siblings(f)) claimed[u] = 1;
  };
  for (int p = 0; p < n; ++p) {
    double best = std::numeric_limits<double>::infinity();
    for (std::size_t j = 0; j < m; ++j) {
      const int f = faces[j];
      if (owner[j] != p || claimed[f]) continue;
      const double a = s.faces.area[f];
      const double density = a > 0 ? s.error(f, part[p]) / a : std::numeric_limits<double>::max();
      if (seed[p] < 0 || density < best) best = density, seed[p] = f;
    }
    if (seed[p] >= 0) claim(p, seed[p]);
  }
  for (int p = 0; p < n; ++p)
    if (seed[p] < 0)
      for (int f : faces)
        if (!claimed[f]) {
          claim(p, f);
          break;
        }
  // Part 0 keeps the region's id, part p becomes k + p - 1.
  s.seeds.assign(k + n - 1, -1);
  for (int p = 0; p < n; ++p) {
    const int id = p == 0 ? region : k + p - 1;
    part[p].fitted_to = 0;
    part[p].id = 0;
    if (p == 0) s.proxies[region] = part[0];
    else s.proxies.push_back(part[p]);
    s.seeds[id] = seed[p];
  }
  flood_within(s, faces);
  return refit(e, before);
}

double merge_regions(Engine& e, int a, int b) {
  VsaState& s = e.s;
  check_region(s, a, "merge");
  check_region(s, b, "merge");
  require(a != b, "HybridVsa::merge: a region cannot merge with itself (" + std::to_string(a) + ")");
  require(adjacent(s, a, b), "HybridVsa::merge: regions " + std::to_string(a) + " and " + std::to_string(b) +
                                 " are not adjacent");
  if (!s.face_error_valid) evaluate_energy(s);
  const double before = s.energy;
  const int keep = std::min(a, b), gone = std::max(a, b);
  // Ids above the removed one move down by one.
  auto renumber = [&](int l) { return l == gone ? keep : l > gone ? l - 1 : l; };
  for (int& l : s.label) l = renumber(l);
  // The merged region's faces from `gone` were not fitted to its proxy.
  for (int& l : s.fit_label) l = l == gone ? -1 : renumber(l);
  s.proxies.erase(s.proxies.begin() + gone);
  s.proxies[keep].fitted_to = 0;
  s.face_error_valid = false;
  return refit(e, before);
}

}  // namespace hvsa::detail
