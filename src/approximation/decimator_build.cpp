// The decimator's set-up: the mesh in its frame with face and constraint
// quadrics (prepare), then flat arrays and vertex-triangle lists (adopt).
#include <algorithm>
#include <cmath>

#include "approximation/decimator.h"
#include "detail/bounding_box.h"

namespace hvsa::detail::collapse {
namespace {

/// Constraint planes through border and non-manifold edges (and region
/// boundaries, with structure), perpendicular to their faces; marks the
/// vertices on a border or non-manifold edge.
void add_constraint_quadrics(DecimatorInput& in, const CollapseOptions& options) {
  // Every (undirected) edge with its faces: border edges have one, non-manifold
  // ones three or more, region boundaries two of different regions.
  struct HalfEdge {
    std::uint64_t key;
    int face;
  };
  const auto& tri = in.triangles;
  const auto& position = in.positions;
  const bool structure = !in.regions.empty();
  std::vector<HalfEdge> edges;
  edges.reserve(3 * tri.size());
  for (std::size_t f = 0; f < tri.size(); ++f)
    for (int i = 0; i < 3; ++i) {
      const std::uint32_t a = tri[f][i], b = tri[f][(i + 1) % 3];
      edges.push_back({(std::uint64_t(std::min(a, b)) << 32) | std::max(a, b), int(f)});
    }
  std::sort(edges.begin(), edges.end(), [](const HalfEdge& x, const HalfEdge& y) {
    return x.key != y.key ? x.key < y.key : x.face < y.face;
  });
  in.feature.assign(position.size(), 0);
  for (std::size_t i = 0; i < edges.size();) {
    std::size_t j = i;
    while (j < edges.size() && edges[j].key == edges[i].key) ++j;
    const int a = int(edges[i].key >> 32), b = int(edges[i].key & 0xffffffffu);
    double weight = 0;
    if (j - i != 2) {
      weight = options.border_weight;
      in.feature[a] = in.feature[b] = 1;
    } else if (structure && in.regions[edges[i].face] != in.regions[edges[i + 1].face]) {
      weight = options.region_boundary_weight;
    }
    if (weight > 0) {
      const Eigen::Vector3d e = position[b] - position[a];
      const double length2 = e.squaredNorm();
      for (std::size_t k = i; k < j; ++k) {
        const auto& t = tri[edges[k].face];
        const Eigen::Vector3d n = (position[t[1]] - position[t[0]]).cross(position[t[2]] - position[t[0]]);
        Eigen::Vector3d m = e.cross(n);
        const double norm = m.norm();
        if (!(norm > 0)) continue;
        m /= norm;
        const Quadric q = Quadric::plane(m, -m.dot(position[a]), options.area_weights ? weight * length2 : weight);
        in.quadrics[a] += q;
        in.quadrics[b] += q;
      }
    }
    i = j;
  }
}

}  // namespace

DecimatorInput prepare(const Mesh& mesh, const CollapseOptions& options) {
  DecimatorInput in;
  const std::size_t nv = mesh.num_vertices();
  if (nv) {
    const detail::BoundingBox box = detail::bounding_box(mesh.positions, mesh.triangles);
    in.centre = box.centre();
    in.diag2 = (box.hi - box.lo).squaredNorm();
  }
  in.positions.resize(nv);
  for (std::size_t v = 0; v < nv; ++v) in.positions[v] = mesh.positions[v] - in.centre;

  // Triangles with a repeated vertex carry no surface; exact duplicates
  // (the same three vertices) would pin their edges forever.
  std::vector<std::pair<std::array<int, 3>, int>> keyed;
  keyed.reserve(mesh.num_faces());
  for (std::size_t f = 0; f < mesh.num_faces(); ++f) {
    const auto& t = mesh.triangles[f];
    if (t[0] == t[1] || t[1] == t[2] || t[0] == t[2]) continue;
    std::array<int, 3> key = t;
    std::sort(key.begin(), key.end());
    keyed.push_back({key, int(f)});
  }
  std::sort(keyed.begin(), keyed.end());
  std::vector<int> kept_faces;
  kept_faces.reserve(keyed.size());
  for (std::size_t i = 0; i < keyed.size(); ++i)
    if (i == 0 || keyed[i].first != keyed[i - 1].first) kept_faces.push_back(keyed[i].second);
  std::sort(kept_faces.begin(), kept_faces.end());  // input order

  const bool structure = !options.regions.empty();
  in.triangles.reserve(kept_faces.size());
  if (structure) in.regions.reserve(kept_faces.size());
  in.source_face = kept_faces;
  for (int f : kept_faces) {
    in.triangles.push_back(mesh.triangles[f]);
    if (structure) in.regions.push_back(options.regions[f]);
  }

  // Face quadrics, weighted by area (a face of zero area adds nothing).
  in.quadrics.assign(nv, Quadric{});
  for (const auto& t : in.triangles) {
    const Eigen::Vector3d& p0 = in.positions[t[0]];
    const Eigen::Vector3d n = (in.positions[t[1]] - p0).cross(in.positions[t[2]] - p0);
    const double twice_area = n.norm();
    if (!(twice_area > 0)) continue;
    const Eigen::Vector3d u = n / twice_area;
    const Quadric q = Quadric::plane(u, -u.dot(p0), options.area_weights ? 0.5 * twice_area : 1.0);
    for (int v : t) in.quadrics[v] += q;
  }
  add_constraint_quadrics(in, options);
  // The scale of a cost: the diagonal squared times a vertex's plane weight.
  double weight = 0;
  for (const Quadric& q : in.quadrics) weight += q.weight();
  const double scale = in.diag2 * weight / std::max<std::size_t>(1, nv);
  in.inverse_cost_scale = scale > 0 && std::isfinite(scale) ? 1.0 / scale : 1.0;
  return in;
}

void Decimator::adopt(DecimatorInput in) {
  const std::size_t nv = in.positions.size();
  centre_ = in.centre;
  diag2_ = in.diag2;
  inverse_cost_scale_ = in.inverse_cost_scale;
  position_ = std::move(in.positions);
  quadric_ = std::move(in.quadrics);
  tri_ = std::move(in.triangles);
  region_ = std::move(in.regions);
  locked_ = std::move(in.locked);
  face_alive_.assign(tri_.size(), 1);
  alive_faces_ = tri_.size();

  // Vertex -> triangle lists (CSR), with room to grow at the tail.
  ref_count_.assign(nv, 0);
  for (const auto& t : tri_)
    for (int v : t) ++ref_count_[v];
  ref_start_.assign(nv, 0);
  std::uint32_t sum = 0;
  for (std::size_t v = 0; v < nv; ++v) ref_start_[v] = sum, sum += ref_count_[v];
  refs_.resize(sum);
  std::vector<std::uint32_t> fill(ref_start_);
  for (std::size_t f = 0; f < tri_.size(); ++f)
    for (int v : tri_[f]) refs_[fill[v]++] = int(f);
  refs_.reserve(2 * sum + 1024);
  refs_compacted_ = sum;

  vertex_alive_.assign(nv, 0);
  for (const auto& t : tri_)
    for (int v : t) vertex_alive_[v] = 1;
  stamp_.assign(nv, 0);
  blocked_.assign(nv, 0);
  scratch_ = Scratch(nv);
}

}  // namespace hvsa::detail::collapse
