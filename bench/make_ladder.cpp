// make_ladder MESH... --out DIR [--levels 3] [--sigma 1e-4] [--seed 1]
//
// The scale ladder of the remeshing benchmark: for each mesh NAME.ext writes
// DIR/NAME_s1.off .. NAME_sL.off (flat midpoint subdivision, 4^l times the
// triangles, the same surface) and NAME_s1_noise.off .. NAME_sL_noise.off
// (each with Gaussian vertex noise of sigma × the bounding-box diagonal).
// Existing files are overwritten.
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <exception>
#include <filesystem>
#include <string>
#include <vector>

#include "hvsa/io.h"
#include "ladder.h"

namespace {

int usage() {
  std::fprintf(stderr,
               "usage: make_ladder MESH... --out DIR [--levels 3] [--sigma 1e-4] [--seed 1]\n");
  return 2;
}

double since(std::chrono::steady_clock::time_point t) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - t).count();
}

}  // namespace

int main(int argc, char** argv) {
  std::vector<std::string> meshes;
  std::string out;
  int levels = 3;
  double sigma = 1e-4;
  unsigned long long seed = 1;
  for (int i = 1; i < argc; ++i) {
    const bool has_value = i + 1 < argc;
    if (!std::strcmp(argv[i], "--out") && has_value) out = argv[++i];
    else if (!std::strcmp(argv[i], "--levels") && has_value) levels = std::atoi(argv[++i]);
    else if (!std::strcmp(argv[i], "--sigma") && has_value) sigma = std::atof(argv[++i]);
    else if (!std::strcmp(argv[i], "--seed") && has_value) seed = std::strtoull(argv[++i], nullptr, 10);
    else if (argv[i][0] == '-' && argv[i][1] == '-') return usage();
    else meshes.push_back(argv[i]);
  }
  if (meshes.empty() || out.empty() || levels < 1 || levels > 6 || !(sigma >= 0)) return usage();
  try {
    std::filesystem::create_directories(out);
    for (const std::string& path : meshes) {
      const std::string name = std::filesystem::path(path).stem().string();
      auto t = std::chrono::steady_clock::now();
      hvsa::Mesh mesh = hvsa::read_mesh(path);
      mesh.source_face.clear();
      std::fprintf(stderr, "%s: %zu triangles, read in %.2f s\n", path.c_str(), mesh.num_faces(), since(t));
      for (int l = 1; l <= levels; ++l) {
        t = std::chrono::steady_clock::now();
        mesh = bench::subdivide_midpoint(mesh);
        const double sub_s = since(t);
        const std::string base = (std::filesystem::path(out) / (name + "_s" + std::to_string(l))).string();
        t = std::chrono::steady_clock::now();
        bench::write_off(base + ".off", mesh);
        const double write_s = since(t);
        t = std::chrono::steady_clock::now();
        const hvsa::Mesh noisy = bench::add_gaussian_noise(mesh, sigma, seed);
        const double noise_s = since(t);
        bench::write_off(base + "_noise.off", noisy);
        std::fprintf(stderr,
                     "  %s.off, %s_noise.off: %zu triangles (subdivide %.2f s, noise %.2f s, write "
                     "%.2f s each)\n",
                     base.c_str(), base.c_str(), mesh.num_faces(), sub_s, noise_s, write_s);
      }
    }
  } catch (const std::exception& e) {
    std::fprintf(stderr, "make_ladder: %s\n", e.what());
    return 1;
  }
  return 0;
}
