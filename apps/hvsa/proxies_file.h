// proxies.json (format "hvsa-proxies", version 1): every region's proxy type,
// parameters in input coordinates, faces, area and energy.
#pragma once
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "hvsa/approximate.h"
#include "hvsa/proxy.h"

namespace hvsa::cli {

nlohmann::json proxies_json(const Result& result, const std::vector<int>& input_labels,
                            const Options& options);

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
