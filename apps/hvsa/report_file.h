// report.json: what `hvsa approximate` writes, and what other commands read back.
#pragma once
#include <nlohmann/json.hpp>
#include <string>

#include "approximate_run.h"

namespace hvsa::cli {

/// Everything report.json holds but the write and total seconds, which the
/// caller adds last.
nlohmann::json approximate_report(const ApproximateArgs& a, const Options& opt, const Mesh& mesh,
                                  const Result& result, const Derived& derived, double read_seconds);

/// report.json's "mesh": {"path": ...} (the absolute path when it exists).
std::string mesh_path_of_report(const nlohmann::json& report, const std::string& path);

}  // namespace hvsa::cli
