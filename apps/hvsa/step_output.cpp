#include "step_output.h"

#include <chrono>
#include <cmath>
#include <cstdio>
#include <filesystem>

#include "atomic_file.h"
#include "progress_line.h"
#include "hvsa/step.h"

namespace hvsa::cli {

StepExport make_primitives_step(const Mesh& mesh, const std::vector<int>& triangle_labels,
                                const std::vector<Region>& regions, std::function<void(double)> progress) {
  const auto start = std::chrono::steady_clock::now();
  StepExport step;
  StepOptions options;
  options.progress = std::move(progress);
  step.text = step_text(mesh, triangle_labels, regions, &step.report, options);
  step.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  return step;
}

nlohmann::json write_primitives_step(const std::string& path, const Mesh& mesh,
                                     const std::vector<int>& triangle_labels,
                                     const std::vector<Region>& regions, bool quiet) {
  StepExport step;
  {
    ProgressLine line("step " + std::filesystem::path(path).filename().string(), quiet);
    step = make_primitives_step(mesh, triangle_labels, regions, line.callback());
  }
  return write_primitives_step(path, step, quiet);
}

nlohmann::json write_primitives_step(const std::string& path, const StepExport& step, bool quiet) {
  const StepReport& report = step.report;
  write_file_atomically(path, step.text);
  nlohmann::json untrimmed = nlohmann::json::array(), faces = nlohmann::json::array();
  double worst_area = 0;
  double worst_tolerance = 0;
  for (const StepFace& f : report.faces) {
    if (!f.trimmed) {
      untrimmed.push_back({{"region", f.region}, {"type", f.type}, {"problem", f.problem},
                           {"bounded_by", f.outlined ? "outline" : "parameter box"}});
      if (!quiet)
        std::fprintf(stderr, "hvsa: %s: face of region %d (%s) bounded by its %s: %s\n", path.c_str(), f.region,
                     f.type.c_str(), f.outlined ? "outline" : "parameter box", f.problem.c_str());
    } else if (f.region_area > 0) {
      worst_area = std::max(worst_area, std::abs(f.area - f.region_area) / f.region_area);
    }
    worst_tolerance = std::max(worst_tolerance, f.edge_tolerance);
    faces.push_back({{"region", f.region},
                     {"type", f.type},
                     {"trimmed", f.trimmed},
                     {"outlined", f.outlined},
                     {"valid", f.valid},
                     {"area", f.area},
                     {"region_area", f.region_area},
                     {"projected_area", f.projected_area},
                     {"edge_tolerance", f.edge_tolerance},
                     {"approximation_error", f.approximation_error}});
  }
  // The name only: report.json is the same wherever the directory is.
  return {{"file", std::filesystem::path(path).filename().string()},
          {"faces", report.faces.size()},
          {"trimmed", report.trimmed},
          {"outlined", report.outlined},
          {"untrimmed", untrimmed},
          {"shells", report.shells},
          {"free_edges", report.free_edges},
          {"valid", report.valid},
          {"max_relative_area_error", worst_area},
          {"max_edge_tolerance", worst_tolerance},
          {"diagonal", report.diagonal},
          {"face_list", faces}};
}

}  // namespace hvsa::cli
