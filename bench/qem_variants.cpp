// qem_variants MESH --faces N [--timing-runs 3] [--crosscheck] [--out DIR]
//
// Every plain-QEM baseline of qem_baselines.h on one mesh: a Markdown table
// of the triangles reached, the Hausdorff and RMS errors in % of the input's
// bounding-box diagonal (hvsa::measure_distance; with --crosscheck also
// CGAL's bounded-error Hausdorff distance, the larger of both reported) and
// the median time of the decimation; the best by Hausdorff marked. --out
// writes each coarse mesh as DIR/NAME_VARIANT.off.
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <exception>
#include <filesystem>
#include <string>
#include <vector>

#include "hvsa/io.h"
#include "ladder.h"
#include "qem_baselines.h"

namespace {

int usage() {
  std::fprintf(stderr,
               "usage: qem_variants MESH --faces N [--timing-runs 3] [--crosscheck] [--out DIR]\n");
  return 2;
}

std::string file_name(const std::string& variant) {
  std::string s;
  for (char c : variant) s += (c == '+' ? '_' : c == ' ' ? '-' : c);
  return s;
}

std::string pct(double v) {
  if (std::isnan(v)) return "n/a";
  char b[32];
  std::snprintf(b, sizeof b, "%.3f", v);
  return b;
}

}  // namespace

int main(int argc, char** argv) {
  std::string mesh_path, out;
  long long faces = -1;
  int runs = 3;
  bool crosscheck = false;
  for (int i = 1; i < argc; ++i) {
    const bool has_value = i + 1 < argc;
    if (!std::strcmp(argv[i], "--faces") && has_value) faces = std::atoll(argv[++i]);
    else if (!std::strcmp(argv[i], "--timing-runs") && has_value) runs = std::atoi(argv[++i]);
    else if (!std::strcmp(argv[i], "--crosscheck")) crosscheck = true;
    else if (!std::strcmp(argv[i], "--out") && has_value) out = argv[++i];
    else if (argv[i][0] == '-' || !mesh_path.empty()) return usage();
    else mesh_path = argv[i];
  }
  if (mesh_path.empty() || faces < 1 || runs < 1) return usage();
  try {
    const hvsa::Mesh input = hvsa::read_mesh(mesh_path);
    const auto variants = bench::measure_variants(
        input, bench::run_qem_variants(input, std::size_t(faces), runs), crosscheck);
    const int best = bench::best_by_hausdorff(variants);
    std::printf("%s: %zu triangles to %lld; errors in %% of the bounding-box diagonal "
                "(hvsa::measure_distance%s), seconds: median of %d runs of the decimation alone "
                "(CGAL: the edge_collapse call; hvsa simplify: the whole call)\n\n",
                mesh_path.c_str(), input.num_faces(), faces,
                crosscheck ? "; CGAL: bounded_error_symmetric_Hausdorff_distance, bound 1e-4 of "
                             "the diagonal; H reported = the larger"
                           : "",
                runs);
    if (crosscheck)
      std::printf("| variant | faces | H %% (sampled) | H %% (CGAL) | H %% reported | RMS %% | seconds | best |\n"
                  "|---|---:|---:|---:|---:|---:|---:|---|\n");
    else
      std::printf("| variant | faces | H %% | RMS %% | seconds | best |\n|---|---:|---:|---:|---:|---|\n");
    for (std::size_t i = 0; i < variants.size(); ++i) {
      const auto& v = variants[i];
      const char* mark = int(i) == best ? "**best**" : "";
      if (crosscheck)
        std::printf("| %s | %zu | %s | %s | %s | %s | %.3f | %s |\n", v.variant.name.c_str(),
                    v.variant.faces, pct(v.error.hausdorff).c_str(), pct(v.error.crosscheck).c_str(),
                    pct(v.error.reported_hausdorff()).c_str(), pct(v.error.rms).c_str(),
                    v.variant.seconds, mark);
      else
        std::printf("| %s | %zu | %s | %s | %.3f | %s |\n", v.variant.name.c_str(), v.variant.faces,
                    pct(v.error.hausdorff).c_str(), pct(v.error.rms).c_str(), v.variant.seconds, mark);
    }
    std::fflush(stdout);
    if (!out.empty()) {
      std::filesystem::create_directories(out);
      const std::string stem = std::filesystem::path(mesh_path).stem().string();
      for (const auto& v : variants)
        bench::write_off((std::filesystem::path(out) / (stem + "_" + file_name(v.variant.name) + ".off")).string(),
                         v.variant.mesh);
      std::fprintf(stderr, "qem_variants: %zu meshes written to %s\n", variants.size(), out.c_str());
    }
  } catch (const std::exception& e) {
    std::fprintf(stderr, "qem_variants: %s\n", e.what());
    return 1;
  }
  return 0;
}
