#include "proxies_reader.h"

#include "hvsa/errors.h"
#include "json_file.h"

namespace hvsa::cli {
namespace {

struct Fields {
  const nlohmann::json& j;
  std::string where;

  const nlohmann::json& at(const char* name) const {
    if (!j.is_object() || !j.contains(name)) throw InputError(where + ": no \"" + name + "\"");
    return j[name];
  }
  double number(const char* name) const {
    const auto& v = at(name);
    if (!v.is_number()) throw InputError(where + ": \"" + name + "\" is not a number");
    return v.get<double>();
  }
  Eigen::Vector3d vec(const char* name) const {
    const auto& v = at(name);
    if (!v.is_array() || v.size() != 3 || !v[0].is_number() || !v[1].is_number() || !v[2].is_number())
      throw InputError(where + ": \"" + name + "\" is not three numbers");
    return {v[0].get<double>(), v[1].get<double>(), v[2].get<double>()};
  }
};

Proxy proxy_of(ProxyType type, const Fields& f) {
  switch (type) {
    case ProxyType::Plane: return Plane{f.vec("point"), f.vec("normal")};
    case ProxyType::Sphere: return Sphere{f.vec("center"), f.number("radius")};
    case ProxyType::Cylinder: return Cylinder{f.vec("point"), f.vec("axis"), f.number("radius")};
    case ProxyType::Cone: return Cone{f.vec("apex"), f.vec("axis"), f.number("half_angle")};
    case ProxyType::Torus:
      return Torus{f.vec("center"), f.vec("axis"), f.number("major_radius"), f.number("minor_radius")};
    case ProxyType::Blend: {
      Blend b;
      const auto& list = f.at("control_points");
      if (!list.is_array() || list.size() < 3)
        throw InputError(f.where + ": \"control_points\" is not a list of at least 3 points");
      for (std::size_t i = 0; i < list.size(); ++i) {
        const nlohmann::json wrap = {{"p", list[i]}};
        b.control.push_back(Fields{wrap, f.where + " control point " + std::to_string(i)}.vec("p"));
      }
      if (f.j.contains("degree") && f.j["degree"] != 2) throw InputError(f.where + ": \"degree\" is not 2");
      b.radius = f.number("radius");
      return b;
    }
  }
  throw InputError(f.where + ": unknown type");
}

}  // namespace

std::vector<Region> regions_of_proxies(const nlohmann::json& proxies, const std::string& path) {
  if (!proxies.is_object() || !proxies.contains("proxies") || !proxies["proxies"].is_array())
    throw InputError(path + ": no \"proxies\" list (not written by hvsa approximate?)");
  const auto& list = proxies["proxies"];
  std::vector<Region> regions(list.size());
  std::vector<char> seen(list.size(), 0);
  for (std::size_t i = 0; i < list.size(); ++i) {
    const auto& p = list[i];
    const std::string where = path + ": proxy " + std::to_string(i);
    const Fields f{p, where};
    const auto& id_field = f.at("id");
    if (!id_field.is_number_integer() || id_field.get<long long>() < 0 ||
        id_field.get<long long>() >= static_cast<long long>(list.size()) || seen[id_field.get<std::size_t>()])
      throw InputError(where + ": \"id\" " + quoted(id_field.dump()) + " is not a new id below " +
                       std::to_string(list.size()));
    const std::size_t id = id_field.get<std::size_t>();
    seen[id] = 1;
    const auto& type_field = f.at("type");
    const auto type = type_field.is_string() ? proxy_type_named(type_field.get<std::string>()) : std::nullopt;
    if (!type) throw InputError(where + ": unknown type " + quoted(type_field.dump()));
    Region& r = regions[id];
    r.id = static_cast<int>(id);
    r.proxy = proxy_of(*type, Fields{f.at("parameters"), where + " parameters"});
    if (!is_valid(r.proxy))
      throw InputError(where + ": invalid " + std::string(type_name(*type)) +
                       " parameters (non-finite, non-positive radius, axis not of unit length?)");
    const auto& flipped = f.at("normal_flipped");
    if (!flipped.is_boolean()) throw InputError(where + ": \"normal_flipped\" is not true or false");
    r.normal_flipped = flipped.get<bool>();
  }
  return regions;
}

}  // namespace hvsa::cli
