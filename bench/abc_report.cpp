// How the ground-truth patches of an annotated ABC model are recovered
// (issue: hybrid proxies): for each patch, the region holding most of its
// area, that share, the region's proxy type and, for a cone patch typed
// cone, the fitted half-angle against the true one (surfaces.txt).
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <map>
#include <sstream>
#include <string>
#include <vector>

#include "hvsa/approximate.h"
#include "hvsa/io.h"

int main(int argc, char** argv) {
  const std::string base = argc > 1 ? argv[1]
                                    : std::string(HVSA_BENCH_SHARED_MESHES) + "/annotated/00000006_0";
  const std::string obj = base + ".obj", labels = base + ".facelabels.txt", surfaces = base + ".surfaces.txt";
  if (!std::filesystem::exists(obj) || !std::filesystem::exists(labels)) {
    std::fprintf(stderr, "missing: %s or %s (the ABC part is only in ../shared)\n", obj.c_str(),
                 labels.c_str());
    return 1;
  }
  const hvsa::Mesh mesh = hvsa::read_mesh(obj);
  std::vector<int> patch;
  std::map<int, std::string> patch_type;
  {
    std::ifstream in(labels);
    int id;
    std::string type;
    while (in >> id >> type) patch.push_back(id), patch_type[id] = type;
  }
  if (patch.size() != mesh.num_faces()) {
    std::fprintf(stderr, "%s: %zu labels for %zu faces\n", labels.c_str(), patch.size(), mesh.num_faces());
    return 1;
  }
  // True half-angles of the cone patches (radians), from surfaces.txt.
  std::map<int, double> true_angle;
  {
    std::ifstream in(surfaces);
    std::string line;
    while (std::getline(in, line)) {
      if (line.empty() || line[0] == '#') continue;
      std::istringstream fields(line);
      int id, n;
      std::string type, radius, angle;
      double x[6];
      if (fields >> id >> type >> n >> x[0] >> x[1] >> x[2] >> x[3] >> x[4] >> x[5] >> radius >> angle &&
          type == "Cone")
        true_angle[id] = std::stod(angle);
    }
  }
  const std::vector<double> area = hvsa::face_areas(mesh);
  const int patches = static_cast<int>(patch_type.size());
  std::printf("ABC 00000006_0: %zu faces, %d ground-truth patches\n\n", mesh.num_faces(), patches);
  for (int k : {patches, 10}) {
    for (hvsa::Metric metric : {hvsa::Metric::L21, hvsa::Metric::L2}) {
      hvsa::Options o;
      o.proxies = k;
      o.metric = metric;
      o.primitives = hvsa::Primitives::all();  // cones are what the chamfers are
      const hvsa::Result r = hvsa::approximate(mesh, o);
      // Overlap areas patch × region.
      std::map<std::pair<int, int>, double> overlap;
      std::map<int, double> patch_area;
      for (std::size_t f = 0; f < mesh.num_faces(); ++f) {
        overlap[{patch[f], r.labels[f]}] += area[f];
        patch_area[patch[f]] += area[f];
      }
      std::printf("### k = %d, metric %s, every type allowed (energy %.6g)\n\n", k,
                  metric == hvsa::Metric::L21 ? "L2,1" : "L2", r.energy);
      std::printf("| patch | type | area | main region | share | region type | half-angle (true) |\n"
                  "|---:|---|---:|---:|---:|---|---|\n");
      double right = 0, total = 0, worst_angle = 0;
      int cones = 0, cones_typed = 0;
      for (const auto& [id, type] : patch_type) {
        int best = -1;
        double best_area = 0;
        for (const auto& [key, a] : overlap)
          if (key.first == id && a > best_area) best_area = a, best = key.second;
        const std::string rtype(hvsa::type_name(r.regions[best].proxy));
        std::string lower = type;
        for (char& c : lower) c = static_cast<char>(std::tolower(c));
        if (lower == rtype) right += best_area;
        total += patch_area[id];
        std::string angle;
        if (type == "Cone") {
          ++cones;
          const auto* cone = std::get_if<hvsa::Cone>(&r.regions[best].proxy);
          if (cone && true_angle.count(id)) {
            ++cones_typed;
            const double deg = 180 / M_PI;
            worst_angle = std::max(worst_angle, std::abs(cone->half_angle - true_angle[id]) * deg);
            char buf[64];
            std::snprintf(buf, sizeof buf, "%.3f° (%.3f°)", cone->half_angle * deg, true_angle[id] * deg);
            angle = buf;
          }
        }
        std::printf("| %d | %s | %.4g | %d | %.1f %% | %s | %s |\n", id, type.c_str(), patch_area[id], best,
                    100 * best_area / patch_area[id], rtype.c_str(), angle.c_str());
      }
      std::printf("\nArea in its patch's main region with the patch's type: %.1f %%. Cone patches typed "
                  "cone: %d of %d, largest half-angle error %.3f°.\n\n",
                  100 * right / total, cones_typed, cones, worst_angle);
    }
  }
  return 0;
}
