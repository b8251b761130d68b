// Lloyd iteration (CSAD04, paper §2): flood from the proxies, refit, and
// keep the best partition seen.
#include <algorithm>
#include <limits>

#include "vsa/engine.h"
#include "vsa/flooding.h"
#include "vsa/region_fitting.h"
#include "vsa/regions.h"

namespace hvsa::detail {

double Engine::step() {
  if (!judging) {
    choose_seeds(s, {});
    flood(s);
  } else {
    faces_of_marked(s, local, local_faces);
    choose_seeds(s, {}, local);
    flood_within(s, local_faces);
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
