#include "outputs.h"

#include <cmath>
#include <sstream>

#include "atomic_file.h"
#include "hvsa/face_data.h"
#include "hvsa/io.h"

namespace hvsa::cli {

std::vector<int> input_face_labels(const Mesh& mesh, const Result& result) {
  if (mesh.source_face.empty()) return result.labels;
  const FaceData faces = compute_face_data(mesh);
  std::vector<int> labels(mesh.num_input_faces(), -1);
  std::vector<double> best(mesh.num_input_faces(), -1.0);
  for (std::size_t t = 0; t < mesh.num_faces(); ++t) {
    const int s = mesh.source_face[t];
    if (faces.area[t] > best[s]) best[s] = faces.area[t], labels[s] = result.labels[t];
  }
  return labels;
}

std::array<std::uint8_t, 3> region_color(int id) {
  // Hues spaced by the golden angle, saturation and value cycling a little so
  // that neighbouring ids stay apart.
  const double h = std::fmod(id * 0.618033988749895, 1.0) * 6.0;
  const double s = 0.55 + 0.35 * ((id * 7) % 3) / 2.0, v = 0.95 - 0.2 * ((id * 5) % 2);
  const int i = static_cast<int>(h);
  const double f = h - i, p = v * (1 - s), q = v * (1 - s * f), t = v * (1 - s * (1 - f));
  double r, g, b;
  switch (i % 6) {
    case 0: r = v, g = t, b = p; break;
    case 1: r = q, g = v, b = p; break;
    case 2: r = p, g = v, b = t; break;
    case 3: r = p, g = q, b = v; break;
    case 4: r = t, g = p, b = v; break;
    default: r = v, g = p, b = q; break;
  }
  auto byte = [](double x) { return static_cast<std::uint8_t>(std::lround(255.0 * x)); };
  return {byte(r), byte(g), byte(b)};
}

void write_labels(const std::string& path, const std::vector<int>& labels) {
  std::string out;
  out.reserve(labels.size() * 4);
  for (int l : labels) out += std::to_string(l) + '\n';
  write_file_atomically(path, out);
}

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

std::string metric_name(Metric m) { return m == Metric::L21 ? "l21" : "l2"; }
std::string seeding_name(Seeding s) {
  switch (s) {
    case Seeding::Hierarchical: return "hierarchical";
    case Seeding::Farthest: return "farthest";
    case Seeding::Random: return "random";
  }
  return "?";
}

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

void write_json(const std::string& path, const nlohmann::json& j) {
  write_file_atomically(path, j.dump(1) + "\n");
}

std::array<std::uint8_t, 3> type_color(ProxyType type) {
  switch (type) {
    case ProxyType::Plane: return {160, 160, 160};
    case ProxyType::Sphere: return {220, 40, 40};
    case ProxyType::Cylinder: return {40, 180, 60};
    case ProxyType::Blend: return {50, 80, 220};
  }
  return {255, 255, 255};
}

void write_segmentation(const std::string& path, const Mesh& mesh, const Result& result,
                        bool by_type) {
  std::vector<std::array<std::uint8_t, 3>> colors(mesh.num_faces());
  for (std::size_t f = 0; f < mesh.num_faces(); ++f)
    colors[f] = by_type ? type_color(type_of(result.regions[result.labels[f]].proxy))
                        : region_color(result.labels[f]);
  write_colored_ply(path, mesh, colors);
}

}  // namespace hvsa::cli
