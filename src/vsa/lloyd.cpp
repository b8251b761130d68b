// Lloyd iteration (CSAD04, paper §2): flood from the proxies, refit, and
// keep the best partition seen.
#include "vsa/engine.h"
#include "vsa/flooding.h"
#include "vsa/region_fitting.h"
#include "vsa/regions.h"

namespace hvsa::detail {

double Engine::step() {
  choose_seeds(s, {});
  flood(s);
  fit_proxies(s);
  evaluate_energy(s);
  ++s.iterations;
  return s.energy;
}

bool Engine::converge(int max_iterations, bool record) {
  Snapshot best = snapshot();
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
    } else if (++misses > convergence().patience) {
      restore(std::move(best));
      return true;
    }
  }
  if (s.energy > best.energy) restore(std::move(best));
  return false;
}

}  // namespace hvsa::detail
