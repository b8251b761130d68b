#include "step_output.h"

#include <chrono>
#include <cmath>
#include <cstdio>
#include <filesystem>

#include "atomic_file.h"
#include "hvsa/step.h"

namespace hvsa::cli {

using Clock = std::chrono::steady_clock;

nlohmann::json write_primitives_step(const std::string& path, const Mesh& mesh,
                                     const std::vector<int>& triangle_labels,
                                     const std::vector<Region>& regions, bool quiet) {
  StepReport report;
  StepOptions options;
  bool shown = false;
  if (!quiet)
    options.progress = [&, start = Clock::now(), last = Clock::now()](double part) mutable {
      const auto now = Clock::now();
      const double elapsed = std::chrono::duration<double>(now - start).count();
      if (part < 1 && std::chrono::duration<double>(now - last).count() < 0.5) return;
      if (!shown && elapsed < 1) return;  // short exports stay silent
      last = now;
      shown = true;
      std::fprintf(stderr, "\r[step] %s %3.0f %%  %.1f s   ", std::filesystem::path(path).filename().c_str(),
                   100 * part, elapsed);
    };
  std::string text = step_text(mesh, triangle_labels, regions, &report, options);
  if (shown) std::fprintf(stderr, "\r%119s\r", "");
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
