// The decimator's set-up: flat arrays, vertex-triangle lists, face and
// constraint quadrics.
#include <algorithm>
#include <cmath>

#include "approximation/decimator.h"
#include "detail/bounding_box.h"

namespace hvsa::detail::collapse {

void Decimator::build(const Mesh& mesh) {
  const std::size_t nv = mesh.num_vertices();
  if (nv) {
    const detail::BoundingBox box = detail::bounding_box(mesh.positions);
    centre_ = box.centre();
    diag2_ = (box.hi - box.lo).squaredNorm();
  }
  position_.resize(nv);
  for (std::size_t v = 0; v < nv; ++v) position_[v] = mesh.positions[v] - centre_;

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

  tri_.reserve(kept_faces.size());
  if (structure_) region_.reserve(kept_faces.size());
  for (int f : kept_faces) {
    tri_.push_back(mesh.triangles[f]);
    if (structure_) region_.push_back(options_.regions[f]);
  }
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

  // Face quadrics, weighted by area (a face of zero area adds nothing).
  quadric_.assign(nv, Quadric{});
  for (const auto& t : tri_) {
    const Eigen::Vector3d& p0 = position_[t[0]];
    const Eigen::Vector3d n = (position_[t[1]] - p0).cross(position_[t[2]] - p0);
    const double twice_area = n.norm();
    if (!(twice_area > 0)) continue;
    const Eigen::Vector3d u = n / twice_area;
    const Quadric q = Quadric::plane(u, -u.dot(p0), options_.area_weights ? 0.5 * twice_area : 1.0);
    for (int v : t) quadric_[v] += q;
  }
  add_constraint_quadrics();
  // The scale of a cost: the diagonal squared times a vertex's plane weight.
  double weight = 0;
  for (const Quadric& q : quadric_) weight += q.weight();
  const double scale = diag2_ * weight / std::max<std::size_t>(1, nv);
  inverse_cost_scale_ = scale > 0 && std::isfinite(scale) ? 1.0 / scale : 1.0;
}

void Decimator::add_constraint_quadrics() {
  // Every (undirected) edge with its faces: border edges have one, non-manifold
  // ones three or more, region boundaries two of different regions.
  struct HalfEdge {
    std::uint64_t key;
    int face;
  };
  std::vector<HalfEdge> edges;
  edges.reserve(3 * tri_.size());
  for (std::size_t f = 0; f < tri_.size(); ++f)
    for (int i = 0; i < 3; ++i) {
      const std::uint32_t a = tri_[f][i], b = tri_[f][(i + 1) % 3];
      edges.push_back({(std::uint64_t(std::min(a, b)) << 32) | std::max(a, b), int(f)});
    }
  std::sort(edges.begin(), edges.end(), [](const HalfEdge& x, const HalfEdge& y) {
    return x.key != y.key ? x.key < y.key : x.face < y.face;
  });
  for (std::size_t i = 0; i < edges.size();) {
    std::size_t j = i;
    while (j < edges.size() && edges[j].key == edges[i].key) ++j;
    const int a = int(edges[i].key >> 32), b = int(edges[i].key & 0xffffffffu);
    double weight = 0;
    if (j - i != 2) {
      weight = options_.border_weight;
    } else if (structure_ && region_[edges[i].face] != region_[edges[i + 1].face]) {
      weight = options_.region_boundary_weight;
    }
    if (weight > 0) {
      const Eigen::Vector3d e = position_[b] - position_[a];
      const double length2 = e.squaredNorm();
      for (std::size_t k = i; k < j; ++k) {
        const auto& t = tri_[edges[k].face];
        const Eigen::Vector3d n =
            (position_[t[1]] - position_[t[0]]).cross(position_[t[2]] - position_[t[0]]);
        Eigen::Vector3d m = e.cross(n);
        const double norm = m.norm();
        if (!(norm > 0)) continue;
        m /= norm;
        const Quadric q = Quadric::plane(m, -m.dot(position_[a]), options_.area_weights ? weight * length2 : weight);
        quadric_[a] += q;
        quadric_[b] += q;
      }
    }
    i = j;
  }
}

}  // namespace hvsa::detail::collapse
