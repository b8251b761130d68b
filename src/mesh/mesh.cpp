#include "detail/bounding_box.h"
#include "hvsa/mesh.h"

#include <cmath>
#include <cstdio>
#include <string>

#include "hvsa/errors.h"

namespace hvsa {

void validate(const Mesh& mesh, const std::string& what) {
  if (mesh.triangles.empty()) throw InputError(what + ": mesh has no faces");
  for (std::size_t v = 0; v < mesh.positions.size(); ++v) {
    if (!mesh.positions[v].allFinite())
      throw InputError(what + ": vertex " + std::to_string(v) + " has a non-finite coordinate");
  }
  const auto nv = static_cast<long long>(mesh.positions.size());
  for (std::size_t f = 0; f < mesh.triangles.size(); ++f) {
    for (int v : mesh.triangles[f]) {
      if (v < 0 || v >= nv)
        throw InputError(what + ": face " + std::to_string(f) + " has vertex index " +
                         std::to_string(v) + " out of range (" + std::to_string(nv) +
                         " vertices)");
    }
  }
  // Areas are squares of lengths and L2 energies fourth powers: outside this
  // range they overflow or underflow a double.
  const double diagonal = bounding_box_diagonal(mesh);
  if (diagonal > 1e60 || (diagonal > 0 && diagonal < 1e-60)) {
    char buf[160];
    std::snprintf(buf, sizeof buf,
                  ": bounding-box diagonal %.3g is outside the supported 1e-60 .. 1e60 "
                  "(areas and energies would overflow or underflow); rescale the mesh",
                  diagonal);
    throw InputError(what + buf);
  }
  if (!mesh.source_face.empty()) {
    if (mesh.source_face.size() != mesh.triangles.size())
      throw InputError(what + ": source_face has the wrong size");
    for (int s : mesh.source_face)
      if (s < 0 || static_cast<std::size_t>(s) >= mesh.num_input_faces())
        throw InputError(what + ": source_face out of range");
  }
}

double bounding_box_diagonal(const Mesh& mesh) {
  return detail::bounding_box(mesh.positions, mesh.triangles).diagonal();
}

}  // namespace hvsa
