// Seeding (CSAD04 §3.4 and CGAL's hierarchical variant): where the k initial
// proxies start. Every connected component of positive area gets a proxy
// first, so that the flooding reaches every face.
#include <algorithm>
#include <numeric>
#include <queue>
#include <tuple>

#include "vsa/seeding.h"
#include "vsa/flooding.h"
#include "vsa/region_fitting.h"
#include "vsa/regions.h"

namespace hvsa::detail {
namespace {

RegionProxy plane_at_face(const VsaState& s, int f) { return {plane_through_face(s.faces, f), false}; }

void report(const VsaState& s, const char* phase) {
  if (s.options.progress)
    s.options.progress({phase, s.iterations, s.num_proxies(), s.energy, "",
                        double(s.num_proxies()) / std::max(1, s.options.proxies)});
}

// Adds one proxy per face of `at`, floods with those seeds forced and refits.
// Two seeds in one input polygon would share it: the later ones are dropped.
void add_proxies(VsaState& s, const std::vector<int>& at) {
  std::vector<int> forced(s.num_proxies(), -1);
  std::vector<int> used;
  for (int f : at) {
    if (std::find(used.begin(), used.end(), s.polygon[f]) != used.end()) continue;
    used.push_back(s.polygon[f]);
    s.proxies.push_back(plane_at_face(s, f));
    forced.push_back(f);
  }
  choose_seeds(s, forced);
  flood(s);
  fit_proxies(s);
  evaluate_energy(s);
}

void relax(VsaState& s, int iterations) {
  for (int it = 0; it < iterations; ++it) {
    choose_seeds(s, {});
    flood(s);
    fit_proxies(s);
    evaluate_energy(s);
  }
}

// One proxy per component of positive area, at a random face with area.
void seed_components(VsaState& s) {
  std::vector<std::vector<int>> candidates(s.num_components);
  for (int f = 0; f < s.num_faces(); ++f)
    if (s.faces.area[f] > 0) candidates[s.component[f]].push_back(f);
  std::vector<int> at;
  for (auto& c : candidates)
    if (!c.empty()) at.push_back(c[s.random.below(c.size())]);
  s.proxies.clear();
  s.label.assign(s.num_faces(), -1);
  add_proxies(s, at);
}

}  // namespace

void seed_farthest(VsaState& s) {
  seed_components(s);
  relax(s, s.options.relaxations);
  report(s, "seeding");
  std::vector<int> count;
  while (s.num_proxies() < s.options.proxies) {
    count = polygons_per_region(s);
    int worst = -1;
    for (int i = 0; i < s.num_proxies(); ++i)
      if (count[i] >= 2 && (worst < 0 || s.region_energy[i] > s.region_energy[worst])) worst = i;
    add_proxies(s, {worst_face(s, worst)});
    relax(s, s.options.relaxations);
    report(s, "seeding");
  }
}

void seed_hierarchical(VsaState& s) {
  seed_components(s);
  relax(s, s.options.relaxations);
  report(s, "seeding");
  std::vector<int> offsets, region_faces, stamp(s.num_faces(), -1), queue;
  while (s.num_proxies() < s.options.proxies) {
    const int n = s.num_proxies();
    const int m = std::min(n, s.options.proxies - n);
    faces_by_region(s, offsets, region_faces);
    // New seeds handed out in proportion to region energy (D'Hondt rule),
    // never more than a region's faces minus one.
    std::vector<double> area(n, 0.0);
    for (int f = 0; f < s.num_faces(); ++f) area[s.label[f]] += s.faces.area[f];
    const std::vector<int> polygons = polygons_per_region(s);
    std::vector<int> extra(n, 0);
    using Key = std::tuple<double, double, int>;
    std::priority_queue<Key> pq;
    for (int i = 0; i < n; ++i)
      if (polygons[i] >= 2) pq.emplace(s.region_energy[i], area[i], -i);
    for (int given = 0; given < m && !pq.empty(); ++given) {
      const int i = -std::get<2>(pq.top());
      pq.pop();
      ++extra[i];
      if (extra[i] < polygons[i] - 1)
        pq.emplace(s.region_energy[i] / (extra[i] + 1), area[i] / (extra[i] + 1), -i);
    }
    // In each region, seeds at the worst faces, each excluding a ball of
    // about size/(2·(extra+1)) faces around it so that they spread out.
    std::vector<int> at;
    for (int i = 0; i < n; ++i) {
      if (extra[i] == 0) continue;
      std::vector<int> order(region_faces.begin() + offsets[i], region_faces.begin() + offsets[i + 1]);
      std::stable_sort(order.begin(), order.end(),
                       [&](int a, int b) { return s.face_error[a] > s.face_error[b]; });
      // The first seed as a teleport would place it (near-ties resolved away
      // from the region's best face).
      std::iter_swap(order.begin(), std::find(order.begin(), order.end(), worst_face(s, order)));
      const int ball = std::max(1, static_cast<int>(order.size()) / (2 * (extra[i] + 1)));
      int placed = 0;
      for (std::size_t j = 0; j < order.size() && placed < extra[i]; ++j) {
        const int f = order[j];
        if (stamp[f] == i) continue;
        at.push_back(f);
        ++placed;
        // Breadth-first ball inside region i.
        queue.assign(1, f);
        stamp[f] = i;
        for (std::size_t q = 0; q < queue.size() && static_cast<int>(queue.size()) < ball; ++q)
          for (int g : s.adjacency.of(queue[q]))
            if (s.label[g] == i && stamp[g] != i) {
              stamp[g] = i;
              queue.push_back(g);
            }
      }
      // The ball may have covered the region: place the rest on any free face.
      for (std::size_t j = 0; j < order.size() && placed < extra[i]; ++j)
        if (std::find(at.end() - placed, at.end(), order[j]) == at.end()) {
          at.push_back(order[j]);
          ++placed;
        }
    }
    std::fill(stamp.begin(), stamp.end(), -1);
    if (at.empty()) break;
    add_proxies(s, at);
    relax(s, s.options.relaxations);
    report(s, "seeding");
  }
}

void seed_random(VsaState& s) {
  seed_components(s);
  std::vector<char> taken(s.num_faces(), 0);
  for (int f : s.seeds)
    for (int u : s.siblings(f)) taken[u] = 1;
  std::vector<int> pool;
  for (int f = 0; f < s.num_faces(); ++f)
    if (!taken[f] && s.faces.area[f] > 0) pool.push_back(f);
  std::vector<int> rest;
  for (int f = 0; f < s.num_faces(); ++f)
    if (!taken[f] && !(s.faces.area[f] > 0)) rest.push_back(f);
  std::vector<int> at;
  while (s.num_proxies() + static_cast<int>(at.size()) < s.options.proxies && !(pool.empty() && rest.empty())) {
    auto& from = pool.empty() ? rest : pool;
    const std::size_t j = s.random.below(from.size());
    const int f = from[j];
    from[j] = from.back();
    from.pop_back();
    if (taken[f]) continue;  // a sibling of an earlier seed
    for (int u : s.siblings(f)) taken[u] = 1;
    at.push_back(f);
  }
  if (!at.empty()) add_proxies(s, at);
  relax(s, s.options.relaxations);
  report(s, "seeding");
}

}  // namespace hvsa::detail
