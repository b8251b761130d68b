#include "support/meshes.h"

#include <cstdlib>
#include <filesystem>

namespace hvsa::test {

namespace {
std::string env_or(const char* name, const char* fallback) {
  const char* v = std::getenv(name);
  return v && *v ? v : fallback;
}
}  // namespace

std::string find_mesh(const std::string& file_name) {
  for (const std::string& dir : {env_or("HVSA_CGAL_MESHES", HVSA_CGAL_MESHES),
                                env_or("HVSA_SHARED_MESHES", HVSA_SHARED_MESHES)}) {
    const auto p = std::filesystem::path(dir) / file_name;
    if (std::filesystem::is_regular_file(p)) return p.string();
  }
  return "";
}

std::string mesh_search_path() {
  return env_or("HVSA_CGAL_MESHES", HVSA_CGAL_MESHES) + std::string(" and ") +
         env_or("HVSA_SHARED_MESHES", HVSA_SHARED_MESHES) +
         " (run scripts/setup.sh to unpack CGAL's meshes)";
}

}  // namespace hvsa::test
