#include "tolerance_run.h"

#include <cstdio>

#include "approximate_run.h"
#include "hvsa/errors.h"

namespace hvsa::cli {
namespace {

ToleranceMeasure measure_of(const ToleranceArgs& t) {
  return t.measure == "rms" ? ToleranceMeasure::Rms : ToleranceMeasure::Hausdorff;
}

}  // namespace

void check_tolerance_args(const ToleranceArgs& t) {
  if (t.automatic() && !t.tolerance)
    throw UsageError("-k auto needs --tolerance T (the accepted error as a fraction of the bounding-box diagonal)");
  if (!t.automatic() && t.tolerance) throw UsageError("--tolerance is for -k auto (got -k " + t.k + ")");
  if (!t.automatic() && t.max_proxies) throw UsageError("--max-proxies is for -k auto (got -k " + t.k + ")");
}

ToleranceResult run_tolerance_search(const ApproximateArgs& a, const Options& opt, const Mesh& mesh) {
  ToleranceOptions t;
  t.tolerance = *a.tolerance.tolerance;
  t.measure = measure_of(a.tolerance);
  t.max_proxies = a.tolerance.max_proxies.value_or(ToleranceArgs::kDefaultMaxProxies);
  t.distance = a.distance;  // the confirmation is report.json's measurement
  if (!a.quiet)
    t.progress = [&](const SearchStep& s) {
      std::fprintf(stderr, "\r%119s\r[auto-k %s] k %d  %s %.4g %%%s (tolerance %.4g %%)  %.1f s\n", "",
                   s.action.c_str(), s.proxies, a.tolerance.measure.c_str(), 100 * s.error,
                   s.full ? "" : " fast", 100 * t.tolerance, s.seconds);
    };
  ToleranceResult r = approximate_to_tolerance(mesh, opt, t);
  if (!a.quiet && !r.met)
    std::fprintf(stderr, "hvsa: -k auto: tolerance %g not met within --max-proxies %d: best %zu regions, %s %g\n",
                 t.tolerance, t.max_proxies, r.result.regions.size(), a.tolerance.measure.c_str(), r.error);
  return r;
}

nlohmann::json tolerance_json(const ToleranceResult& r, const ToleranceArgs& t) {
  nlohmann::json steps = nlohmann::json::array();
  for (const SearchStep& s : r.log)
    steps.push_back({{"action", s.action}, {"k", s.proxies}, {"error", s.error}, {"met", s.met},
                     {"measurement", s.full ? "full" : "fast"}, {"seconds", s.seconds}});
  int parameters = 0;
  for (const Region& g : r.result.regions) parameters += parameter_count(g.proxy);
  return {{"tolerance", *t.tolerance},
          {"measure", t.measure},
          {"max_proxies", t.max_proxies.value_or(ToleranceArgs::kDefaultMaxProxies)},
          {"met", r.met},
          {"k", r.result.regions.size()},
          {"error", r.error},
          {"parameters", parameters},
          {"steps", steps}};
}

}  // namespace hvsa::cli
