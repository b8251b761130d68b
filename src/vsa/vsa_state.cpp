#include "detail/group_by_key.h"
#include "vsa/vsa_state.h"

#include <algorithm>
#include <string>

#include "hvsa/errors.h"

namespace hvsa::detail {

void initialize(VsaState& s, const Mesh& mesh, const Options& options) {
  s.options = options;
  s.random = Random(options.seed);
  s.faces = compute_face_data(mesh);
  s.adjacency = build_face_adjacency(mesh.triangles);
  s.num_components = label_components(s.adjacency, s.component);
  s.component_has_area.assign(s.num_components, 0);
  for (int f = 0; f < s.num_faces(); ++f)
    if (s.faces.area[f] > 0) s.component_has_area[s.component[f]] = 1;
  s.num_area_components =
      static_cast<int>(std::count(s.component_has_area.begin(), s.component_has_area.end(), 1));
  if (s.num_area_components == 0) throw InputError("mesh has zero total area");
  // Input polygons (identity when every input face is a triangle).
  const int nf = s.num_faces();
  s.polygon.resize(nf);
  for (int f = 0; f < nf; ++f) s.polygon[f] = mesh.source_face.empty() ? f : mesh.source_face[f];
  s.num_polygons = mesh.source_face.empty() ? nf : static_cast<int>(mesh.num_input_faces());
  group_by_key(s.num_polygons, [&](auto&& emit) {
    for (int f = 0; f < nf; ++f) emit(s.polygon[f], f);
  }, s.polygon_offsets, s.polygon_faces);
  for (int p = 0; p < s.num_polygons; ++p)
    if (s.polygon_offsets[p + 1] == s.polygon_offsets[p])
      throw InputError("input face " + std::to_string(p) + " has no triangle");
  if (options.proxies > s.num_polygons)
    throw InputError("k = " + std::to_string(options.proxies) + " exceeds the number of faces (" +
                     std::to_string(s.num_polygons) + ")");
  if (options.proxies < s.num_area_components)
    throw InputError("k = " + std::to_string(options.proxies) + " is less than the number of " +
                     "connected components (" + std::to_string(s.num_area_components) +
                     "): k must be at least " + std::to_string(s.num_area_components));
}

}  // namespace hvsa::detail
