// CGAL Efficient RANSAC's best configuration on an annotated mesh, scored
// against its ground truth (bench/ransac_reference.h), as one markdown row.
//   ransac_report MESH LABELS [--points N] [--seed S]
// LABELS: one line per input face, "patch_id type", type one of Plane
// Sphere Cylinder Cone Torus (any case), as the ABC parts' .facelabels.txt.
#include <cctype>
#include <cstdio>
#include <exception>
#include <filesystem>
#include <fstream>
#include <map>
#include <string>
#include <vector>

#include "hvsa/io.h"
#include "ransac_reference.h"

namespace {

struct Labels {
  std::vector<int> patch;  // per input face, remapped to 0..n−1 in increasing id order
  std::vector<hvsa::ProxyType> patch_type;
  std::vector<int> patch_id;  // the file's id of each patch
};

Labels read_labels(const std::string& path) {
  std::ifstream in(path);
  if (!in) throw std::runtime_error(path + ": cannot read");
  std::vector<int> ids;
  std::map<int, hvsa::ProxyType> type_of_id;
  std::string line;
  for (int line_number = 1; std::getline(in, line); ++line_number) {
    if (line.find_first_not_of(" \t\r") == std::string::npos) continue;
    char name[32] = {};
    int id = 0;
    if (std::sscanf(line.c_str(), "%d %31s", &id, name) != 2)
      throw std::runtime_error(path + ":" + std::to_string(line_number) + ": expected \"patch_id type\"");
    std::string lower(name);
    for (char& c : lower) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
    const std::optional<hvsa::ProxyType> type = hvsa::proxy_type_named(lower);
    if (!type || *type == hvsa::ProxyType::Blend)
      throw std::runtime_error(path + ":" + std::to_string(line_number) + ": unknown type " + name);
    const auto [it, inserted] = type_of_id.emplace(id, *type);
    if (!inserted && it->second != *type)
      throw std::runtime_error(path + ":" + std::to_string(line_number) + ": patch " + std::to_string(id) +
                               " given two types");
    ids.push_back(id);
  }
  Labels labels;
  std::map<int, int> index_of_id;
  for (const auto& [id, type] : type_of_id) {
    index_of_id[id] = static_cast<int>(labels.patch_type.size());
    labels.patch_type.push_back(type);
    labels.patch_id.push_back(id);
  }
  labels.patch.reserve(ids.size());
  for (int id : ids) labels.patch.push_back(index_of_id[id]);
  return labels;
}

int usage() {
  std::fprintf(stderr, "usage: ransac_report MESH LABELS [--points N] [--seed S]\n");
  return 2;
}

}  // namespace

int main(int argc, char** argv) try {
  if (argc < 3 || argc % 2 == 0) return usage();
  int points = 100000;
  unsigned seed = 0;
  for (int i = 3; i + 1 < argc; i += 2) {
    const std::string option = argv[i];
    if (option == "--points") {
      points = std::stoi(argv[i + 1]);
      if (points < 1) return usage();
    } else if (option == "--seed") {
      seed = static_cast<unsigned>(std::stoul(argv[i + 1]));
    } else {
      return usage();
    }
  }
  const std::string mesh_path = argv[1];
  const hvsa::Mesh mesh = hvsa::read_mesh(mesh_path);
  const Labels labels = read_labels(argv[2]);
  if (labels.patch.size() != mesh.num_input_faces()) {
    std::fprintf(stderr, "%s: %zu labels for %zu faces\n", argv[2], labels.patch.size(), mesh.num_input_faces());
    return 1;
  }
  // Labels are per input face; polygons were cut into triangles.
  std::vector<int> patch(mesh.num_faces());
  for (std::size_t t = 0; t < mesh.num_faces(); ++t)
    patch[t] = labels.patch[mesh.source_face.empty() ? t : std::size_t(mesh.source_face[t])];

  const hvsa::bench::RansacResult r = hvsa::bench::ransac_best(mesh, patch, labels.patch_type, points, seed);
  std::printf("| mesh | faces | points | normals | epsilon | cluster epsilon | normal threshold | min points | "
              "shapes | type accuracy | patches recovered | s (chosen run) | s (sweep, runs) |\n"
              "|---|---:|---:|---|---:|---:|---:|---:|---:|---:|---:|---:|---:|\n");
  std::printf("| %s | %zu | %d | %s | %.3g × diag | %.3g × diag | %.2f | %d | %d | %.1f %% | %d / %d | %.2f | "
              "%.1f (%d) |\n",
              std::filesystem::path(mesh_path).filename().string().c_str(), mesh.num_faces(), r.points,
              std::string(hvsa::bench::sample_normals_name(r.normals)).c_str(), r.epsilon, r.cluster_epsilon,
              r.normal_threshold, r.min_points, r.shapes, 100 * r.score.type_accuracy, r.score.recovered,
              r.score.patches, r.seconds, r.sweep_seconds, r.runs);

  // Where each patch went: its matched shape (one-to-one, by shared area).
  const std::vector<double> area = hvsa::face_areas(mesh);
  std::vector<double> patch_area(labels.patch_type.size(), 0.0), unassigned(labels.patch_type.size(), 0.0);
  double total = 0;
  for (std::size_t f = 0; f < area.size(); ++f) {
    patch_area[patch[f]] += area[f], total += area[f];
    if (r.face_shape[f] < 0) unassigned[patch[f]] += area[f];
  }
  std::printf("\n| patch | type | area | matched shape | its type | coverage | in no shape | recovered |\n"
              "|---:|---|---:|---:|---|---:|---:|---|\n");
  for (std::size_t p = 0; p < labels.patch_type.size(); ++p) {
    const int g = r.score.match[p];
    const std::string shape = g < 0 ? "none" : std::to_string(g);
    const std::string type =
        g < 0 ? "" : r.shape_type[g] ? std::string(hvsa::type_name(*r.shape_type[g])) : "other";
    std::printf("| %d | %s | %.2f %% | %s | %s | %.1f %% | %.1f %% | %s |\n", labels.patch_id[p],
                std::string(hvsa::type_name(labels.patch_type[p])).c_str(), 100 * patch_area[p] / total,
                shape.c_str(), type.c_str(), 100 * r.score.coverage[p], 100 * unassigned[p] / patch_area[p],
                r.score.patch_recovered[p] ? "yes" : "no");
  }
  return 0;
} catch (const std::exception& e) {
  std::fprintf(stderr, "ransac_report: %s\n", e.what());
  return 1;
}
