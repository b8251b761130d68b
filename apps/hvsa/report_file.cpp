#include "report_file.h"

#include <filesystem>
#include <map>

#include <tbb/global_control.h>

#include "json_file.h"
#include "outputs.h"

#include "hvsa/errors.h"

namespace hvsa::cli {
namespace {

namespace fs = std::filesystem;

nlohmann::json error_json(const std::optional<hvsa::DistanceReport>& e) {
  if (!e) return nullptr;
  const double diag = e->diagonal > 0 ? e->diagonal : 1.0;
  return {{"hausdorff", e->hausdorff},
          {"hausdorff_relative", e->hausdorff / diag},
          {"rms", e->rms},
          {"rms_relative", e->rms / diag},
          {"input_to_output_max", e->a_to_b.max},
          {"output_to_input_max", e->b_to_a.max},
          {"diagonal", e->diagonal},
          {"samples", {e->a_to_b.samples, e->b_to_a.samples}}};
}

}  // namespace

nlohmann::json partition_report(const Options& opt, const std::string& primitives, const Mesh& mesh,
                                const Result& result) {
  nlohmann::json phases = nlohmann::json::array();
  for (const auto& ph : result.phases)
    phases.push_back({{"name", ph.name}, {"iterations", ph.iterations}, {"teleports", ph.teleports},
                      {"energy", ph.energy}, {"seconds", ph.seconds}});
  std::map<std::string, int> types;
  for (const auto& r : result.regions) ++types[std::string(hvsa::type_name(r.proxy))];
  return {
      {"mesh", {{"vertices", mesh.num_vertices()},
                {"triangles", mesh.num_faces()},
                {"input_faces", mesh.num_input_faces()},
                {"components", result.components}}},
      // -1 for "up to k" keeps report.json version 1 as it was.
      {"options", {{"k", opt.proxies},
                   {"metric", hvsa::cli::metric_name(opt.metric)},
                   {"seeding", hvsa::cli::seeding_name(opt.seeding)},
                   {"seed", opt.seed},
                   {"max_iters", opt.planar.max_iterations},
                   {"tol", opt.planar.tolerance},
                   {"relaxations", opt.relaxations},
                   {"max_teleports", opt.max_teleports.value_or(-1)},
                   {"teleport_batch", opt.teleport_batch},
                   {"teleport_iterations", opt.planar.teleport_iterations},
                   {"patience", opt.planar.patience},
                   {"hybrid_tol", opt.hybrid.tolerance},
                   {"hybrid_patience", opt.hybrid.patience},
                   {"hybrid_teleport_iterations", opt.hybrid.teleport_iterations},
                   {"curvature_rings", opt.curvature_rings},
                   {"type_margin", opt.type_margin},
                   {"max_radius_ratio", opt.fit.max_radius_ratio},
                   {"max_axis_spread", opt.fit.max_axis_spread},
                   {"primitives", primitives},
                   {"multiresolution", opt.multiresolution.enabled ? "auto" : "off"},
                   {"coarse_above", opt.multiresolution.min_faces},
                   {"coarse_faces", opt.multiresolution.coarse_faces},
                   {"fine_iters", opt.multiresolution.fine.max_iterations}}},
      // Triangles of the coarse copy the partition was converged on (0: none).
      {"coarse_faces", result.coarse_faces},
      {"regions", result.regions.size()},
      {"phases", phases},
      {"regions_by_type", types},
      {"energy", result.energy},
      {"partition_energy", result.partition_energy},
      {"energy_per_iteration", result.energy_history},
      {"iterations", result.iterations},
      {"converged", result.converged},
      {"teleports", {{"kept", result.teleports}, {"tried", result.teleports_tried}}},
      {"seconds", {{"setup", result.timings.setup},
                   {"seeding", result.timings.seeding},
                   {"lloyd", result.timings.lloyd},
                   {"teleport", result.timings.teleport},
                   // What the seconds were measured with (the results do not depend on it).
                   {"threads", tbb::global_control::active_value(tbb::global_control::max_allowed_parallelism)}}}};
}

nlohmann::json remeshed_json(const RemeshOptions& used, const RemeshResult& remeshed,
                             const std::string& variant) {
  return {{"target_faces", used.target_faces},
          {"triangles", remeshed.mesh.num_faces()},
          {"vertices", remeshed.mesh.num_vertices()},
          {"target_reached", remeshed.target_reached},
          {"anchors", remeshed.anchors},
          {"structure_relaxed", remeshed.structure_relaxed},
          {"self_intersecting_triangles", remeshed.self_intersecting},
          {"variant", variant},
          {"source", used.source == hvsa::RemeshSource::Input ? "input" : "projected"},
          {"placement", used.placement == hvsa::RemeshPlacement::OnProxies ? "proxies" : "quadric"},
          {"boundary_factor", used.boundary_factor},
          {"anchor_factor", used.anchor_factor},
          {"boundary_weight", used.boundary_weight},
          {"fit_rounds", remeshed.fit_rounds},
          {"fit_power", used.fit_power}};
}

// nlohmann::json keeps its keys sorted, so the parts added here land where
// they always did: the file is the same byte for byte.
nlohmann::json approximate_report(const ApproximateArgs& a, const Options& opt, const Mesh& mesh,
                                  const Result& result, const Derived& derived, double read_seconds) {
  nlohmann::json report = partition_report(opt, a.primitives, mesh, result);
  report["command"] = "approximate";
  report["mesh"]["path"] = a.mesh;
  report["mesh"]["absolute_path"] = fs::absolute(a.mesh).lexically_normal().string();
  const MeshDefects& d = derived.defects;
  report["mesh"]["defects"] = {{"repeated_vertex_triangles", d.repeated_vertex_triangles},
                               {"zero_area_triangles", d.zero_area_triangles},
                               {"duplicate_triangles", d.duplicate_triangles},
                               {"non_manifold_edges", d.non_manifold_edges},
                               {"border_edges", d.border_edges}};
  report["projected"] = {{"vertices", derived.projected.num_vertices()},
                         {"triangles", derived.projected.num_faces()},
                         {"error", error_json(derived.projected_error)}};
  report["remeshed"] = remeshed_json(derived.remesh_options, derived.remeshed, a.remesh_variant);
  report["remeshed"]["error"] = error_json(derived.remeshed_error);
  nlohmann::json& seconds = report["seconds"];
  seconds["read"] = read_seconds;
  seconds["project"] = derived.seconds_project;
  seconds["remesh"] = derived.seconds_remesh;
  seconds["errors"] = derived.seconds_errors;
  return report;
}

namespace {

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

}  // namespace

std::string mesh_of_report_file(const std::string& path, const std::string& hint) {
  const std::string mesh = mesh_path_of_report(read_json_file(path), path);
  if (!std::filesystem::exists(mesh)) throw InputError(path + ": its mesh " + mesh + " does not exist" + hint);
  return mesh;
}

}  // namespace hvsa::cli
