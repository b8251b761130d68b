// `hvsa export-step OUTDIR`: primitives.step from an `approximate` output
// directory (proxies.json, labels.txt and the mesh: segmentation.ply, written
// by the same run, or the mesh report.json names when segmentation.ply is
// missing or holds polygons' triangles).
#include <cstdio>
#include <filesystem>
#include <optional>
#include <fstream>

#include "atomic_file.h"
#include "commands.h"
#include "hvsa/errors.h"
#include "hvsa/io.h"
#include "json_file.h"
#include "labels_file.h"
#include "proxies_file.h"
#include "proxies_reader.h"
#include "report_file.h"
#include "progress_line.h"
#include "step_output.h"

namespace hvsa::cli {
namespace {

namespace fs = std::filesystem;

struct ExportStepArgs {
  std::string outdir, mesh;
  bool quiet = false;
};

int run_export_step(const ExportStepArgs& a);

}  // namespace

// Registered beside the arguments it fills.
Command add_export_step_command(CLI::App& parent) {
  auto args = std::make_shared<ExportStepArgs>();
  ExportStepArgs& a = *args;
  auto* cmd = parent.add_subcommand(
      "export-step",
      "Write OUTDIR/primitives.step (ISO 10303-21): one face per region on its plane, sphere, "
      "cylinder, cone, torus or blend pipe, trimmed by the region's boundary and sewn into "
      "shells, from an `approximate` output directory (proxies.json, labels.txt, "
      "segmentation.ply or the mesh report.json names)");
  cmd->add_option("OUTDIR", a.outdir, "An `hvsa approximate` output directory")->required();
  cmd->add_option("--mesh", a.mesh, "The input mesh, instead of segmentation.ply or report.json's");
  cmd->add_flag("-q,--quiet", a.quiet, "Nothing on stderr but errors");
  return {cmd, [args] { return run_export_step(*args); }};
}

namespace {

// Lines of labels.txt with something on them (its reader checks the rest).
std::size_t count_labels(const std::string& path) {
  std::ifstream in(path);
  if (!in) throw InputError(path + ": cannot open file (missing?)");
  std::size_t n = 0;
  for (std::string line; std::getline(in, line);)
    if (line.find_first_not_of(" \t\r") != std::string::npos) ++n;
  return n;
}

int run_export_step(const ExportStepArgs& a) {
  const fs::path dir(a.outdir);
  std::error_code ec;
  if (!fs::is_directory(dir, ec))
    throw InputError(a.outdir + (fs::exists(dir, ec) ? ": not a directory" : ": no such directory"));
  const std::string proxies_path = (dir / "proxies.json").string();
  const std::string labels_path = (dir / "labels.txt").string();
  const std::string report_path = (dir / "report.json").string();
  const nlohmann::json proxies = read_json_file(proxies_path);
  const std::vector<Region> regions = regions_of_proxies(proxies, proxies_path);

  std::string mesh_path = a.mesh;
  std::optional<Mesh> read;
  if (mesh_path.empty()) {
    const fs::path seg = dir / "segmentation.ply";
    const std::size_t labels = count_labels(labels_path);
    if (fs::exists(seg)) {
      Mesh m = read_mesh_shown(seg.string(), a.quiet);
      if (m.num_faces() == labels) mesh_path = seg.string(), read = std::move(m);
    }
    if (mesh_path.empty())
      mesh_path = mesh_of_report_file(report_path,
                                      " and segmentation.ply does not fit labels.txt (pass --mesh)");
  }
  const Mesh mesh = read ? std::move(*read) : read_mesh_shown(mesh_path, a.quiet);
  const std::vector<int> labels = read_labels(labels_path, mesh.num_input_faces());
  face_types_of_proxies(proxies, proxies_path, mesh.num_input_faces());
  check_labels_match_proxies(labels, labels_path, proxies, proxies_path);
  std::vector<int> triangle_labels(mesh.num_faces());
  for (std::size_t t = 0; t < mesh.num_faces(); ++t)
    triangle_labels[t] = labels[mesh.source_face.empty() ? t : static_cast<std::size_t>(mesh.source_face[t])];

  const fs::path out = dir / kStepFile;
  if (fs::exists(out) && !fs::is_regular_file(out))
    throw InputError(out.string() + ": exists and is not a regular file");
  const nlohmann::json section = write_primitives_step(out.string(), mesh, triangle_labels, regions, a.quiet);
  // report.json, when there, learns what this file holds.
  if (fs::exists(report_path)) {
    try {
      nlohmann::json report = read_json_file(report_path);
      if (report.is_object()) {
        report["step"] = section;
        write_json(report_path, report);
      }
    } catch (const InputError&) {
      // A broken report.json is not this command's business.
    }
  }
  if (!a.quiet)
    std::fprintf(stderr, "hvsa: %s: %zu faces, %zu trimmed, %zu bounded by their outline, %zu free edges\n",
                 out.string().c_str(), section["faces"].get<std::size_t>(), section["trimmed"].get<std::size_t>(),
                 section["outlined"].get<std::size_t>(), section["free_edges"].get<std::size_t>());
  return 0;
}

}  // namespace

}  // namespace hvsa::cli
