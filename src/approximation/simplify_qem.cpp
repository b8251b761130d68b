// hvsa::simplify_qem: the decimator alone (plain QEM, no structure rules),
// in one pass over the whole mesh. Its own file: `hvsa simplify` and the
// benchmarks' QEM baselines use it without the remeshing around it.
#include "approximation/edge_collapse.h"
#include "hvsa/remesh.h"

namespace hvsa {

Mesh simplify_qem(const Mesh& mesh, std::size_t target_faces, const std::function<void(double)>& progress) {
  detail::check_collapse_size(mesh, "simplify");
  detail::CollapseOptions co;
  co.target_faces = target_faces;
  if (progress) co.progress = detail::collapse_progress(mesh.num_faces(), target_faces, progress);
  detail::CollapseResult c = detail::collapse_edges(mesh, co);
  Mesh out;
  out.positions = std::move(c.positions);
  out.triangles = std::move(c.triangles);
  return out;
}

}  // namespace hvsa
