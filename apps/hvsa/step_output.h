// primitives.step in an output directory, and its "step" section of
// report.json: shared by `hvsa approximate` and `hvsa export-step`.
#pragma once
#include <functional>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "hvsa/approximate.h"
#include "hvsa/mesh.h"
#include "hvsa/step.h"

namespace hvsa::cli {

inline constexpr const char* kStepFile = "primitives.step";

/// primitives.step made in memory, before anything is written (`hvsa
/// approximate` makes it beside the remesh and the errors).
struct StepExport {
  std::string text;
  StepReport report;
  double seconds = 0;  ///< making it
};

/// `progress` (may be empty) is called with the fraction done.
StepExport make_primitives_step(const Mesh& mesh, const std::vector<int>& triangle_labels,
                                const std::vector<Region>& regions,
                                std::function<void(double)> progress = {});

/// Writes `path` atomically; returns the report section. Unless quiet, says
/// on stderr which faces are bounded by their parameter box instead of
/// their region's boundary.
nlohmann::json write_primitives_step(const std::string& path, const StepExport& step, bool quiet);

/// Both, with a progress line unless quiet.
nlohmann::json write_primitives_step(const std::string& path, const Mesh& mesh,
                                     const std::vector<int>& triangle_labels,
                                     const std::vector<Region>& regions, bool quiet);

}  // namespace hvsa::cli
