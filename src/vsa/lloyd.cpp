// Lloyd iteration (CSAD04, paper §2): flood from the proxies, refit, and
// keep the best partition seen.
#include <algorithm>
#include <limits>

#include "vsa/engine.h"
#include "vsa/flooding.h"
#include "vsa/region_fitting.h"
#include "vsa/regions.h"

namespace hvsa::detail {

namespace {

// A region that traded under this part of its area in a local step barely
// moved its proxy: Lloyd's boundaries jitter by a few faces even when
// settled, and re-flooding such regions would spread a teleport's judge over
// the whole mesh. Against the whole-mesh judge on 24 bench cases (4 meshes,
// both metrics, k = 27, 30, 33): every change marked, 0.95x the energy and
// 0.99x the time; this, 0.93x and 0.88x.
constexpr double kSettled = 0.02;

// After a local step over `faces` (labelled `before` ahead of it): the
// regions that traded more than kSettled of their area, and their
// neighbours.
std::vector<char> regions_to_reflood(const VsaState& s, const std::vector<int>& faces,
                                     const std::vector<int>& before) {
  const int k = s.num_proxies();
  std::vector<double> moved(k, 0.0), area(k, 0.0);
  for (std::size_t j = 0; j < faces.size(); ++j) {
    const int f = faces[j], now = s.label[f], was = before[j];
    area[now] += s.faces.area[f];
    if (now != was) moved[now] += s.faces.area[f], moved[was] += s.faces.area[f];
  }
  std::vector<char> changed(k, 0);
  for (int i = 0; i < k; ++i) changed[i] = moved[i] > kSettled * area[i];
  std::vector<char> marked = changed;
  for (int f : faces)
    if (changed[s.label[f]])
      for (int g : s.adjacency.of(f)) marked[s.label[g]] = 1;
  return marked;
}

}  // namespace

double Engine::step() {
  if (!judging) {
    choose_seeds(s, {});
    flood(s);
  } else {
    faces_of_marked(s, local, local_faces);
    local_before.resize(local_faces.size());
    for (std::size_t j = 0; j < local_faces.size(); ++j) local_before[j] = s.label[local_faces[j]];
    choose_seeds(s, {}, local);
    flood_within(s, local_faces);
    local = regions_to_reflood(s, local_faces, local_before);
  }
  fit_proxies(s);
  evaluate_energy(s);
  ++s.iterations;
  return s.energy;
}

bool Engine::converge(int max_iterations, bool record) {
  return settle(max_iterations, record, std::numeric_limits<double>::infinity());
}

bool Engine::converge_below(int max_iterations, double to_beat) {
  settle(max_iterations, false, to_beat);
  return s.energy < to_beat;
}

bool Engine::settle(int max_iterations, bool record, double to_beat) {
  // Lloyd's gains shrink as it settles. A run whose energy stays above
  // to_beat by more than twice its larger recent gain times the iterations
  // left will not get below it in time, and is cut short. (Once the gain
  // alone, not twice it, cut teleports that would have been kept: bunny00
  // at k = 200, L2, ended 12 % higher.)
  constexpr double kSafety = 2.0;
  Snapshot best = snapshot();
  double last_gain = 0;
  int misses = 0;
  for (int it = 0; it < max_iterations; ++it) {
    // A local re-convergence with no region left to change has settled.
    if (judging && std::find(local.begin(), local.end(), 1) == local.end()) break;
    step();
    if (s.energy < best.energy) {
      const double gain = best.energy - s.energy;
      const double previous = best.energy;
      best = snapshot();
      misses = 0;
      if (record) s.history.push_back(s.energy);
      report("lloyd");
      if (gain <= convergence().tolerance * previous) return true;
      const int left = max_iterations - it - 1;
      if (last_gain > 0 && s.energy - kSafety * std::max(gain, last_gain) * left > to_beat) return false;
      last_gain = gain;
    } else if (++misses > convergence().patience) {
      restore(std::move(best));
      return true;
    }
  }
  if (s.energy > best.energy) restore(std::move(best));
  return false;
}

}  // namespace hvsa::detail
