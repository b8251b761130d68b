// report.json: what `hvsa approximate` writes, and what other commands read back.
#pragma once
#include <nlohmann/json.hpp>
#include <string>

#include "approximate_run.h"

namespace hvsa::cli {

/// What report.json says of the partition alone: "mesh" (sizes),
/// "options", "coarse_faces", "regions", "phases", "regions_by_type",
/// "energy" (of the proxies delivered), "partition_energy" (the engine's,
/// before the polish by distance), "energy_per_iteration", "iterations",
/// "converged", "teleports"
/// and "seconds" (setup, seeding, lloyd, teleport, threads). `primitives` is
/// the list as given (--primitives).
nlohmann::json partition_report(const Options& opt, const std::string& primitives, const Mesh& mesh,
                                const Result& result);

/// report.json's "remeshed" but its "error": the options used and what came out.
nlohmann::json remeshed_json(const RemeshOptions& used, const RemeshResult& remeshed,
                             const std::string& variant);

/// Everything report.json holds but the write and total seconds, which the
/// caller adds last.
nlohmann::json approximate_report(const ApproximateArgs& a, const Options& opt, const Mesh& mesh,
                                  const Result& result, const Derived& derived, double read_seconds);

/// The mesh that the report.json at `path` names ("mesh": {"path": ...}, the
/// absolute path when it exists). \throw InputError when the file names none,
/// or "PATH: its mesh M does not exist" + `hint` when it is not there.
std::string mesh_of_report_file(const std::string& path, const std::string& hint);

}  // namespace hvsa::cli
