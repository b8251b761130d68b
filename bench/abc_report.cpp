// How the ground-truth patches of an annotated ABC model are recovered
// (issue: hybrid proxies): for each patch, the region holding most of its
// area, that share, and the region's proxy type. Cones are not among the
// paper's types; the report shows what they become.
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
  const std::string obj = base + ".obj", labels = base + ".facelabels.txt";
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
  const std::vector<double> area = hvsa::face_areas(mesh);
  const int patches = static_cast<int>(patch_type.size());
  std::printf("ABC 00000006_0: %zu faces, %d ground-truth patches\n\n", mesh.num_faces(), patches);
  for (int k : {patches, 10}) {
    for (hvsa::Metric metric : {hvsa::Metric::L21, hvsa::Metric::L2}) {
      hvsa::Options o;
      o.proxies = k;
      o.metric = metric;
      const hvsa::Result r = hvsa::approximate(mesh, o);
      // Overlap areas patch × region.
      std::map<std::pair<int, int>, double> overlap;
      std::map<int, double> patch_area;
      for (std::size_t f = 0; f < mesh.num_faces(); ++f) {
        overlap[{patch[f], r.labels[f]}] += area[f];
        patch_area[patch[f]] += area[f];
      }
      std::printf("### k = %d, metric %s (energy %.6g)\n\n", k,
                  metric == hvsa::Metric::L21 ? "L2,1" : "L2", r.energy);
      std::printf("| patch | type | area | main region | share | region type |\n|---:|---|---:|---:|---:|---|\n");
      double right = 0, total = 0;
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
        std::printf("| %d | %s | %.4g | %d | %.1f %% | %s |\n", id, type.c_str(), patch_area[id], best,
                    100 * best_area / patch_area[id], rtype.c_str());
      }
      std::printf("\nArea in its patch's main region with the patch's type: %.1f %% "
                  "(cones count as wrong: no cone type).\n\n", 100 * right / total);
    }
  }
  return 0;
}
