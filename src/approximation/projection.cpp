#include "detail/group_by_key.h"
#include "hvsa/projection.h"

#include <string>

#include "hvsa/errors.h"
#include "hvsa/mesh.h"

namespace hvsa {

Mesh project_vertices(const Mesh& mesh, const Result& result) {
  if (result.labels.size() != mesh.num_faces())
    throw InputError("labels: " + std::to_string(result.labels.size()) + " labels for " +
                     std::to_string(mesh.num_faces()) + " triangles");
  const std::size_t nv = mesh.num_vertices();
  const int k = static_cast<int>(result.regions.size());

  for (std::size_t f = 0; f < mesh.num_faces(); ++f) {
    const int r = result.labels[f];
    if (r < 0 || r >= k)
      throw InputError("labels: triangle " + std::to_string(f) + " has region " +
                       std::to_string(r) + ", outside 0.." + std::to_string(k - 1));
  }
  // Regions per vertex, as a flat CSR list (deduplicated below), through
  // the triangles with area: a triangle of no area (below 1e-12 of the
  // squared diagonal, as mesh_defects counts them) holds no surface, and a
  // region of such triangles alone has a proxy fitted to nothing that would
  // pull its vertices off the surface (the tester's cube with degenerate
  // triangles: a vertex moved by 0.15, 9 % of the diagonal). A vertex of
  // such triangles alone keeps them.
  const double diagonal = bounding_box_diagonal(mesh);
  const std::vector<double> area = face_areas(mesh);
  const double tiny = 1e-12 * diagonal * diagonal;
  std::vector<char> has_area_face(nv, 0);
  for (std::size_t f = 0; f < mesh.num_faces(); ++f)
    if (area[f] > tiny)
      for (int v : mesh.triangles[f]) has_area_face[v] = 1;
  std::vector<std::size_t> start;
  std::vector<int> region_of;
  detail::group_by_key(nv, [&](auto&& emit) {
    for (std::size_t f = 0; f < mesh.num_faces(); ++f)
      for (int v : mesh.triangles[f])
        if (area[f] > tiny || !has_area_face[v]) emit(v, result.labels[f]);
  }, start, region_of);

  Mesh out = mesh;
  for (std::size_t v = 0; v < nv; ++v) {
    Eigen::Vector3d sum = Eigen::Vector3d::Zero();
    int count = 0;
    for (std::size_t i = start[v]; i < start[v + 1]; ++i) {
      const int r = region_of[i];
      bool seen = false;
      for (std::size_t j = start[v]; j < i && !seen; ++j) seen = region_of[j] == r;
      if (seen) continue;
      const Eigen::Vector3d p = project(result.regions[r].proxy, mesh.positions[v]);
      if (!p.allFinite()) continue;  // a proxy that cannot project this point: skip it
      sum += p;
      ++count;
    }
    if (count > 0) out.positions[v] = sum / count;
  }
  return out;
}

}  // namespace hvsa
