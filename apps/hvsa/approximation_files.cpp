#include "approximation_files.h"

#include <algorithm>
#include <filesystem>
#include <charconv>
#include <fstream>
#include <sstream>

#include "hvsa/errors.h"

namespace hvsa::cli {
namespace {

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

}  // namespace

std::vector<int> read_labels(const std::string& path, std::size_t input_faces) {
  const std::string text = read_text(path);
  std::vector<int> labels;
  labels.reserve(input_faces);
  std::size_t line = 0, begin = 0;
  while (begin < text.size()) {
    std::size_t end = text.find('\n', begin);
    if (end == std::string::npos) end = text.size();
    ++line;
    std::string_view field(text.data() + begin, end - begin);
    if (!field.empty() && field.back() == '\r') field.remove_suffix(1);
    int id = -1;
    const auto [ptr, ec] = std::from_chars(field.data(), field.data() + field.size(), id);
    if (ec != std::errc() || ptr != field.data() + field.size() || id < 0)
      throw InputError(path + ":" + std::to_string(line) + ": " + quoted(std::string(field)) +
                       " is not a region id (a non-negative integer per line)");
    labels.push_back(id);
    begin = end + 1;
  }
  if (labels.size() != input_faces)
    throw InputError(path + ": " + std::to_string(labels.size()) + " labels for a mesh of " +
                     std::to_string(input_faces) + " faces (labels.txt of another mesh?)");
  return labels;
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

std::string mesh_path_of_report(const nlohmann::json& report, const std::string& path) {
  if (!report.is_object() || !report.contains("mesh") || !report["mesh"].is_object() ||
      !report["mesh"].contains("path") || !report["mesh"]["path"].is_string())
    throw InputError(path + ": no \"mesh\": {\"path\": ...} (not written by hvsa approximate?)");
  // The path as typed is relative to where approximate ran; the absolute one
  // works from anywhere while the mesh stays where it was.
  if (report["mesh"].contains("absolute_path") && report["mesh"]["absolute_path"].is_string()) {
    const std::string absolute = report["mesh"]["absolute_path"].get<std::string>();
    if (std::filesystem::exists(absolute)) return absolute;
  }
  return report["mesh"]["path"].get<std::string>();
}

std::vector<ProxyType> face_types_of_proxies(const nlohmann::json& proxies,
                                             const std::string& path, std::size_t input_faces) {
  if (!proxies.is_object() || !proxies.contains("proxies") || !proxies["proxies"].is_array())
    throw InputError(path + ": no \"proxies\" list (not written by hvsa approximate?)");
  std::vector<int> type_of_face(input_faces, -1);
  const auto& list = proxies["proxies"];
  for (std::size_t i = 0; i < list.size(); ++i) {
    const auto& p = list[i];
    const std::string where = path + ": proxy " + std::to_string(i);
    if (!p.is_object() || !p.contains("type") || !p["type"].is_string() || !p.contains("faces") ||
        !p["faces"].is_array())
      throw InputError(where + " has no \"type\" string or \"faces\" list");
    const std::string name = p["type"].get<std::string>();
    const auto named = proxy_type_named(name);
    const int type = named ? static_cast<int>(*named) : -1;
    if (type < 0) throw InputError(where + ": unknown type " + quoted(name));
    for (const auto& f : p["faces"]) {
      if (!f.is_number_integer() || f.get<long long>() < 0 ||
          f.get<long long>() >= static_cast<long long>(input_faces))
        throw InputError(where + ": face " + quoted(f.dump()) + " is not a face index below " +
                         std::to_string(input_faces));
      int& slot = type_of_face[f.get<std::size_t>()];
      if (slot >= 0) throw InputError(where + ": face " + f.dump() + " is in two proxies");
      slot = type;
    }
  }
  std::vector<ProxyType> types(input_faces);
  for (std::size_t f = 0; f < input_faces; ++f) {
    if (type_of_face[f] < 0)
      throw InputError(path + ": face " + std::to_string(f) + " is in no proxy (proxies.json of "
                       "another mesh?)");
    types[f] = static_cast<ProxyType>(type_of_face[f]);
  }
  return types;
}

void check_labels_match_proxies(const std::vector<int>& labels, const std::string& labels_path,
                                const nlohmann::json& proxies, const std::string& proxies_path) {
  // face_types_of_proxies has checked the list and its face indices.
  const auto& list = proxies["proxies"];
  for (std::size_t i = 0; i < list.size(); ++i) {
    const auto& p = list[i];
    const long long id = p.contains("id") && p["id"].is_number_integer() ? p["id"].get<long long>()
                                                                         : static_cast<long long>(i);
    for (const auto& f : p["faces"]) {
      const std::size_t face = f.get<std::size_t>();
      if (labels[face] != id)
        throw InputError(labels_path + ":" + std::to_string(face + 1) + ": region " +
                         std::to_string(labels[face]) + ", but " + proxies_path + " puts face " +
                         std::to_string(face) + " in region " + std::to_string(id) +
                         " (files of different runs?)");
    }
  }
}

}  // namespace hvsa::cli
