// `hvsa approximate -k auto --tolerance T`: the search's arguments, its
// progress on stderr and its section of report.json.
#pragma once
#include <nlohmann/json.hpp>
#include <optional>
#include <string>

#include "hvsa/tolerance.h"

namespace hvsa::cli {

struct ApproximateArgs;

// -k, --tolerance, --tolerance-measure and --max-proxies as typed.
struct ToleranceArgs {
  std::string k;                     // "auto" or a count
  std::optional<double> tolerance;   // --tolerance
  std::string measure = "hausdorff";  // --tolerance-measure
  std::optional<int> max_proxies;    // --max-proxies
  static constexpr int kDefaultMaxProxies = 500;
  bool automatic() const { return k == "auto"; }
};

// The combinations that make no sense. \throw UsageError
void check_tolerance_args(const ToleranceArgs& t);

// Runs the search with the options of the run; one line per step on stderr
// unless `quiet`.
ToleranceResult run_tolerance_search(const ApproximateArgs& a, const Options& opt, const Mesh& mesh);

// report.json's "tolerance" section.
nlohmann::json tolerance_json(const ToleranceResult& r, const ToleranceArgs& t);

}  // namespace hvsa::cli
