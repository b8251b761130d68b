// Colours and names the output files share (each file has its own
// writer and reader: labels_file, proxies_file, json_file, report_file).
#pragma once
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "hvsa/approximate.h"
#include "hvsa/mesh.h"

namespace hvsa::cli {

/// A distinct, deterministic colour per region id.
std::array<std::uint8_t, 3> region_color(int id);

/// Colours by region, or by proxy type with the paper's colours.
void write_segmentation(const std::string& path, const Mesh& mesh, const Result& result,
                        bool by_type = false);
/// "plane, sphere, cylinder, cone, torus" + last_separator + "blend".
std::string type_names(const std::string& last_separator);
/// "plane RGB 160,160,160, sphere RGB 220,40,40, ...": the colours of --color-by type.
std::string type_colours();

std::string metric_name(Metric m);
std::string seeding_name(Seeding s);

}  // namespace hvsa::cli
