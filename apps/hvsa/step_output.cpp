#include "step_output.h"

#include <cmath>
#include <cstdio>
#include <filesystem>

#include "atomic_file.h"
#include "progress_line.h"
#include "hvsa/step.h"

namespace hvsa::cli {

nlohmann::json write_primitives_step(const std::string& path, const Mesh& mesh,
                                     const std::vector<int>& triangle_labels,
                                     const std::vector<Region>& regions, bool quiet) {
  StepReport report;
  StepOptions options;
  std::string text;
  {
    ProgressLine line("step " + std::filesystem::path(path).filename().string(), quiet);
    options.progress = line.callback();
    text = step_text(mesh, triangle_labels, regions, &report, options);
  }
  write_file_atomically(path, text);
  nlohmann::json untrimmed = nlohmann::json::array(), faces = nlohmann::json::array();
  double worst_area = 0;
  double worst_tolerance = 0;
  for (const StepFace& f : report.faces) {
    if (!f.trimmed) {
      untrimmed.push_back({{"region", f.region}, {"type", f.type}, {"problem", f.problem}});
      if (!quiet)
        std::fprintf(stderr, "hvsa: %s: face of region %d (%s) bounded by its parameter box: %s\n",
                     path.c_str(), f.region, f.type.c_str(), f.problem.c_str());
    } else if (f.region_area > 0) {
      worst_area = std::max(worst_area, std::abs(f.area - f.region_area) / f.region_area);
    }
    worst_tolerance = std::max(worst_tolerance, f.edge_tolerance);
    faces.push_back({{"region", f.region},
                     {"type", f.type},
                     {"trimmed", f.trimmed},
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
