#include "outputs.h"

#include <cmath>
#include <sstream>

#include "atomic_file.h"
#include "hvsa/io.h"

namespace hvsa::cli {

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



std::string metric_name(Metric m) { return m == Metric::L21 ? "l21" : "l2"; }
std::string seeding_name(Seeding s) {
  switch (s) {
    case Seeding::Hierarchical: return "hierarchical";
    case Seeding::Farthest: return "farthest";
    case Seeding::Random: return "random";
  }
  return "?";
}



std::string type_names(const std::string& last_separator) {
  std::string names;
  const auto types = all_proxy_types();
  for (std::size_t i = 0; i < types.size(); ++i)
    names += (i == 0 ? "" : i + 1 == types.size() ? last_separator : ", ") + std::string(type_name(types[i]));
  return names;
}

std::string type_colours() {
  std::string list;
  for (ProxyType t : all_proxy_types()) {
    const auto c = type_colour(t);
    list += (list.empty() ? "" : ", ") + std::string(type_name(t)) + " RGB " + std::to_string(c[0]) + "," +
            std::to_string(c[1]) + "," + std::to_string(c[2]);
  }
  return list;
}

void write_segmentation(const std::string& path, const Mesh& mesh, const Result& result,
                        bool by_type) {
  std::vector<std::array<std::uint8_t, 3>> colors(mesh.num_faces());
  for (std::size_t f = 0; f < mesh.num_faces(); ++f)
    colors[f] = by_type ? type_colour(type_of(result.regions[result.labels[f]].proxy))
                        : region_color(result.labels[f]);
  write_file_atomically(path, colored_ply(mesh, colors));
}

}  // namespace hvsa::cli
