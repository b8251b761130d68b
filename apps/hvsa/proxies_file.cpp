#include "proxies_file.h"

#include "hvsa/errors.h"
#include "json_file.h"
#include "outputs.h"

namespace hvsa::cli {
namespace {
nlohmann::json vec(const Eigen::Vector3d& v) { return {v.x(), v.y(), v.z()}; }

nlohmann::json proxy_parameters(const Proxy& proxy) {
  return std::visit(
      [](const auto& p) -> nlohmann::json {
        using T = std::decay_t<decltype(p)>;
        if constexpr (std::is_same_v<T, Plane>) {
          return {{"point", vec(p.point)}, {"normal", vec(p.normal)}};
        } else if constexpr (std::is_same_v<T, Sphere>) {
          return {{"center", vec(p.center)}, {"radius", p.radius}};
        } else if constexpr (std::is_same_v<T, Cylinder>) {
          return {{"point", vec(p.point)}, {"axis", vec(p.axis)}, {"radius", p.radius}};
        } else if constexpr (std::is_same_v<T, Cone>) {
          return {{"apex", vec(p.apex)}, {"axis", vec(p.axis)}, {"half_angle", p.half_angle}};
        } else if constexpr (std::is_same_v<T, Torus>) {
          return {{"center", vec(p.center)}, {"axis", vec(p.axis)}, {"major_radius", p.major_radius},
                  {"minor_radius", p.minor_radius}};
        } else {
          static_assert(std::is_same_v<T, Blend>);
          nlohmann::json control = nlohmann::json::array();
          for (const auto& c : p.control) control.push_back(vec(c));
          // Clamped uniform knots over m = #control - 2 segments, on [0, 1].
          const int m = static_cast<int>(p.control.size()) - 2;
          nlohmann::json knots = nlohmann::json::array();
          for (int i = 0; i < 3; ++i) knots.push_back(0.0);
          for (int i = 1; i < m; ++i) knots.push_back(double(i) / m);
          for (int i = 0; i < 3; ++i) knots.push_back(1.0);
          const auto& P = p.control;
          return {{"degree", 2},
                  {"control_points", control},
                  {"knots", knots},
                  {"radius", p.radius},
                  {"start_ray", {{"origin", vec(P.front())}, {"direction", vec((P[0] - P[1]).normalized())}}},
                  {"end_ray", {{"origin", vec(P.back())},
                               {"direction", vec((P[P.size() - 1] - P[P.size() - 2]).normalized())}}}};
        }
      },
      proxy);
}
}  // namespace

nlohmann::json proxies_json(const Result& result, const std::vector<int>& input_labels,
                            const Options& options) {
  std::vector<std::vector<int>> faces(result.regions.size());
  for (std::size_t f = 0; f < input_labels.size(); ++f) faces[input_labels[f]].push_back(static_cast<int>(f));
  nlohmann::json list = nlohmann::json::array();
  for (const Region& r : result.regions) {
    list.push_back({{"id", r.id},
                    {"type", std::string(type_name(r.proxy))},
                    {"parameters", proxy_parameters(r.proxy)},
                    {"normal_flipped", r.normal_flipped},
                    {"face_count", faces[r.id].size()},
                    {"area", r.area},
                    {"energy", r.energy},
                    {"faces", faces[r.id]}});
  }
  return {{"format", "hvsa-proxies"},
          {"version", 1},
          {"coordinates", "input"},
          {"metric", metric_name(options.metric)},
          {"energy", result.energy},
          {"proxies", list}};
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
