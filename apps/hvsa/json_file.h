// JSON files of an output directory: read with the line of a syntax error,
// written atomically; and the small text helpers the readers share.
#pragma once
#include <nlohmann/json.hpp>
#include <string>

namespace hvsa::cli {

/// A JSON file; a syntax error names its line.
nlohmann::json read_json_file(const std::string& path);
void write_json(const std::string& path, const nlohmann::json& j);

/// The whole file; InputError "PATH: cannot open file (missing?)" otherwise.
std::string read_text(const std::string& path);
/// 'text', cut after 40 characters, for error messages.
std::string quoted(std::string s);

}  // namespace hvsa::cli
