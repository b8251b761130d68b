// orient_consistently: the orientation step of read_mesh for a mesh that
// did not come from a file (the Python module's arrays).
#include <algorithm>
#include <array>
#include <cstdint>
#include <vector>

#include "hvsa/io.h"
#include "io/soup.h"

namespace hvsa {

namespace {

/// Whether two triangles run along an edge in the same direction (or one
/// triangle is listed twice): the orientation is not consistent there.
bool has_repeated_directed_edge(const Mesh& mesh) {
  std::vector<std::uint64_t> directed;
  directed.reserve(3 * mesh.num_faces());
  for (const auto& t : mesh.triangles)
    for (int i = 0; i < 3; ++i) {
      const auto a = static_cast<std::uint32_t>(t[i]), b = static_cast<std::uint32_t>(t[(i + 1) % 3]);
      if (a != b) directed.push_back(std::uint64_t(a) << 32 | b);
    }
  std::sort(directed.begin(), directed.end());
  return std::adjacent_find(directed.begin(), directed.end()) != directed.end();
}

}  // namespace

bool orient_consistently(Mesh& mesh) {
  if (!has_repeated_directed_edge(mesh)) return false;
  io::Soup soup;
  soup.points.reserve(mesh.positions.size());
  for (const auto& p : mesh.positions) soup.points.emplace_back(p.x(), p.y(), p.z());
  soup.polygons.reserve(mesh.num_faces());
  for (const auto& t : mesh.triangles)
    soup.polygons.push_back(io::Polygon{std::size_t(t[0]), std::size_t(t[1]), std::size_t(t[2])});
  io::orient(soup);
  bool turned = false;
  for (std::size_t f = 0; f < mesh.num_faces(); ++f) {
    const auto& q = soup.polygons[f];
    const std::array<int, 3> now{int(q[0]), int(q[1]), int(q[2])};
    // The same vertices, maybe another start: turned only when reversed.
    const auto& t = mesh.triangles[f];
    const bool same = (now[0] == t[0] && now[1] == t[1]) || (now[0] == t[1] && now[1] == t[2]) ||
                      (now[0] == t[2] && now[1] == t[0]);
    turned = turned || !same;
    mesh.triangles[f] = now;
  }
  return turned;
}

}  // namespace hvsa
