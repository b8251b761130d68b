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

/// Every face's label must be the id of the proxy whose "faces" hold it
/// (labels.txt and proxies.json of the same run); the error names the line
/// of labels.txt.
void check_labels_match_proxies(const std::vector<int>& labels, const std::string& labels_path,
                                const nlohmann::json& proxies, const std::string& proxies_path);

}  // namespace hvsa::cli
