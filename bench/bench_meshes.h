// What several benches share: the mesh finder (CGAL's meshes first, then the
// developer set) and the median of repeated timings.
#pragma once
#include <algorithm>
#include <filesystem>
#include <string>
#include <vector>

namespace bench {

inline std::string find_mesh(const std::string& name) {
  for (const std::string& dir : {std::string(HVSA_BENCH_CGAL_MESHES), std::string(HVSA_BENCH_SHARED_MESHES)}) {
    const auto p = std::filesystem::path(dir) / name;
    if (std::filesystem::exists(p)) return p.string();
  }
  return "";
}

inline double median(std::vector<double> v) {
  std::sort(v.begin(), v.end());
  return v[v.size() / 2];
}

}  // namespace bench
