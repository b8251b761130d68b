#include <cerrno>
#include <cstdio>
#include <cstring>
#include <fstream>
#include <sstream>

#include "hvsa/errors.h"
#include "hvsa/io.h"

namespace hvsa {


std::string colored_ply(const Mesh& mesh, const std::vector<std::array<std::uint8_t, 3>>& face_colors) {
  // A plain PLY writer: CGAL's writers need a manifold Surface_mesh, and a
  // segmentation must show non-manifold input as it is.
  std::ostringstream out(std::ios::binary);
  out << "ply\nformat binary_little_endian 1.0\ncomment written by hvsa\n"
      << "element vertex " << mesh.positions.size() << "\n"
      << "property double x\nproperty double y\nproperty double z\n"
      << "element face " << mesh.triangles.size() << "\n"
      << "property list uchar int vertex_indices\n"
      << "property uchar red\nproperty uchar green\nproperty uchar blue\nend_header\n";
  static_assert(sizeof(double) == 8 && sizeof(int) == 4);
  auto put = [&](const void* p, std::size_t n) { out.write(static_cast<const char*>(p), n); };
  for (const auto& p : mesh.positions) put(p.data(), 3 * sizeof(double));
  for (std::size_t f = 0; f < mesh.triangles.size(); ++f) {
    const std::uint8_t three = 3;
    put(&three, 1);
    put(mesh.triangles[f].data(), 3 * sizeof(int));
    const auto c = f < face_colors.size() ? face_colors[f] : std::array<std::uint8_t, 3>{200, 200, 200};
    put(c.data(), 3);
  }
  return out.str();
}

void write_colored_ply(const std::string& path, const Mesh& mesh,
                       const std::vector<std::array<std::uint8_t, 3>>& face_colors) {
  // Next to `path`, then renamed: an interrupted write leaves no half file.
  const std::string tmp = path + ".tmp";
  {
    std::ofstream file(tmp, std::ios::binary);
    const std::string bytes = colored_ply(mesh, face_colors);
    file.write(bytes.data(), static_cast<std::streamsize>(bytes.size()));
    file.close();
    if (!file) {
      std::remove(tmp.c_str());
      throw InputError(path + ": cannot write");
    }
  }
  if (std::rename(tmp.c_str(), path.c_str()) != 0) {
    std::remove(tmp.c_str());
    throw InputError(path + ": cannot replace (" + std::string(std::strerror(errno)) + ")");
  }
}

}  // namespace hvsa
