// Reading proxies.json back into regions (proxy, normal_flipped): what
// `hvsa export-step` needs of an output directory.
#pragma once
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "hvsa/approximate.h"

namespace hvsa::cli {

/// The regions of proxies.json in id order (ids 0..k-1, each once), with
/// their proxy and normal_flipped; `faces` and `area` are left empty.
/// \throw InputError "PATH: proxy I: problem" for a missing or invalid field.
std::vector<Region> regions_of_proxies(const nlohmann::json& proxies, const std::string& path);

}  // namespace hvsa::cli
