#include <cerrno>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <unistd.h>

#include "hvsa/errors.h"
#include "hvsa/io.h"

namespace hvsa {

namespace {
// Devices, FIFOs and terminals (-o /dev/stdout, -o /dev/null) are written
// in place: a rename would replace them with a regular file.
void write_in_place(const std::string& path, const std::string& content) {
  std::ofstream out(path, std::ios::binary);
  if (!out) throw InputError(path + ": cannot write (" + std::strerror(errno) + ")");
  out.write(content.data(), static_cast<std::streamsize>(content.size()));
  out.flush();
  if (!out) throw InputError(path + ": write failed");
}
}  // namespace

void write_file_atomically(const std::string& given, const std::string& content) {
  namespace fs = std::filesystem;
  std::string path = given;
  std::error_code ec;
  if (fs::exists(fs::symlink_status(given, ec))) {
    const fs::file_status st = fs::status(given, ec);  // through links
    if (!fs::exists(st)) throw InputError(given + ": is a symbolic link to nothing");
    if (fs::is_directory(st)) throw InputError(given + ": is a directory");
    if (!fs::is_regular_file(st)) return write_in_place(given, content);
    // A link to a regular file: the file is replaced, the link kept.
    if (fs::is_symlink(fs::symlink_status(given, ec))) {
      const fs::path target = fs::canonical(given, ec);
      if (ec) throw InputError(given + ": cannot resolve the link (" + ec.message() + ")");
      path = target.string();
    }
  }
  // Same directory as the target, so that the rename is atomic.
  const std::string tmp = path + ".tmp." + std::to_string(::getpid());
  {
    std::ofstream out(tmp, std::ios::binary | std::ios::trunc);
    if (!out) throw InputError(given + ": cannot write file (" + std::strerror(errno) + ")");
    out.write(content.data(), static_cast<std::streamsize>(content.size()));
    out.flush();
    if (!out) {
      std::remove(tmp.c_str());
      throw InputError(given + ": write failed (disk full?)");
    }
  }
  fs::rename(tmp, path, ec);
  if (ec) {
    std::remove(tmp.c_str());
    throw InputError(given + ": cannot rename temporary file (" + ec.message() + ")");
  }
}

void write_colored_ply(const std::string& path, const Mesh& mesh,
                       const std::vector<std::array<std::uint8_t, 3>>& face_colors) {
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
  write_file_atomically(path, out.str());
}

}  // namespace hvsa
