// Reading back what `hvsa approximate` wrote to its output directory, for
// `hvsa render`. Every problem is an InputError "PATH[:LINE]: problem".
#pragma once
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "hvsa/proxy.h"

namespace hvsa::cli {

/// labels.txt: one non-negative region id per line, exactly `input_faces` of them.
std::vector<int> read_labels(const std::string& path, std::size_t input_faces);

/// A JSON file; a syntax error names its line.
nlohmann::json read_json_file(const std::string& path);

/// report.json's "mesh": {"path": ...}.
std::string mesh_path_of_report(const nlohmann::json& report, const std::string& path);

/// The proxy type of each input face from proxies.json's "proxies" (their
/// "type" and "faces"); every face must be in exactly one proxy.
std::vector<ProxyType> face_types_of_proxies(const nlohmann::json& proxies,
                                             const std::string& path, std::size_t input_faces);

}  // namespace hvsa::cli
