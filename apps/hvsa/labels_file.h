// labels.txt: one region id per input face, one per line.
#pragma once
#include <cstddef>
#include <string>
#include <vector>

namespace hvsa::cli {

void write_labels(const std::string& path, const std::vector<int>& labels);
/// Exactly `input_faces` non-negative ids; an error names the line.
std::vector<int> read_labels(const std::string& path, std::size_t input_faces);

}  // namespace hvsa::cli
