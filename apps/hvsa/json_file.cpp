#include "json_file.h"

#include <algorithm>
#include <fstream>
#include <sstream>

#include "hvsa/errors.h"
#include "atomic_file.h"

namespace hvsa::cli {

std::string read_text(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw InputError(path + ": cannot open file (missing?)");
  std::ostringstream ss;
  ss << in.rdbuf();
  if (in.bad()) throw InputError(path + ": cannot read file");
  return ss.str();
}

std::string quoted(std::string s) {
  if (s.size() > 40) s = s.substr(0, 40) + "...";
  return "'" + s + "'";
}

nlohmann::json read_json_file(const std::string& path) {
  const std::string text = read_text(path);
  try {
    return nlohmann::json::parse(text);
  } catch (const nlohmann::json::parse_error& e) {
    const std::size_t at = std::min<std::size_t>(e.byte > 0 ? e.byte - 1 : 0, text.size());
    const auto line = 1 + std::count(text.begin(), text.begin() + static_cast<std::ptrdiff_t>(at), '\n');
    // nlohmann's message after its "parse error at line L, column C: " prefix.
    std::string why = e.what();
    if (const auto p = why.find("column "); p != std::string::npos)
      if (const auto q = why.find(": ", p); q != std::string::npos) why = why.substr(q + 2);
    throw InputError(path + ":" + std::to_string(line) + ": invalid JSON (" + why + ")");
  }
}

void write_json(const std::string& path, const nlohmann::json& j) {
  write_file_atomically(path, j.dump(1) + "\n");
}

}  // namespace hvsa::cli
