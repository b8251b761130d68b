// primitives.step in an output directory, and its "step" section of
// report.json: shared by `hvsa approximate` and `hvsa export-step`.
#pragma once
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "hvsa/approximate.h"
#include "hvsa/mesh.h"

namespace hvsa::cli {

inline constexpr const char* kStepFile = "primitives.step";

/// Writes `path` atomically; returns the report section. Unless quiet, says
/// on stderr which faces are bounded by their parameter box instead of
/// their region's boundary.
nlohmann::json write_primitives_step(const std::string& path, const Mesh& mesh,
                                     const std::vector<int>& triangle_labels,
                                     const std::vector<Region>& regions, bool quiet);

}  // namespace hvsa::cli
