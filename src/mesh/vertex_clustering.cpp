#include "mesh/vertex_clustering.h"

#include <Eigen/Eigenvalues>
#include <array>
#include <algorithm>
#include <cmath>
#include <cstdint>
#include <limits>

#include <tbb/parallel_for.h>

#include "detail/bounding_box.h"

namespace hvsa::detail {
namespace {

// Cell coordinates take 21 bits each in the packed key.
constexpr int kCellBits = 21;
constexpr std::int64_t kMaxCells = (std::int64_t(1) << kCellBits) - 1;

struct CellKey {
  std::uint64_t cell;
  int component;
  int vertex;
  bool operator<(const CellKey& o) const {
    return cell < o.cell || (cell == o.cell && (component < o.component || (component == o.component && vertex < o.vertex)));
  }
  bool same_cell(const CellKey& o) const { return cell == o.cell && component == o.component; }
};

// Cell of every vertex for cell size h; returns the number of cells.
int assign_cells(const Mesh& mesh, const std::vector<int>& vertex_component, const Eigen::Vector3d& low,
                 double h, std::vector<CellKey>& keys, std::vector<int>& cell_of) {
  const std::size_t nv = mesh.positions.size();
  keys.resize(nv);
  for (std::size_t v = 0; v < nv; ++v) {
    const Eigen::Vector3d c = (mesh.positions[v] - low) / h;
    std::uint64_t packed = 0;
    for (int a = 0; a < 3; ++a) {
      const auto i = static_cast<std::uint64_t>(std::clamp<std::int64_t>(std::int64_t(std::floor(c[a])), 0, kMaxCells));
      packed = (packed << kCellBits) | i;
    }
    keys[v] = {packed, vertex_component[v], static_cast<int>(v)};
  }
  std::sort(keys.begin(), keys.end());
  cell_of.assign(nv, -1);
  int cells = 0;
  for (std::size_t j = 0; j < nv; ++j) {
    if (j > 0 && !keys[j].same_cell(keys[j - 1])) ++cells;
    cell_of[keys[j].vertex] = cells;
  }
  return nv ? cells + 1 : 0;
}

}  // namespace

ClusteredMesh cluster_vertices(const Mesh& mesh, std::span<const int> component, std::size_t target_faces) {
  ClusteredMesh out;
  const std::size_t nv = mesh.positions.size(), nf = mesh.triangles.size();
  if (nf == 0) return out;
  // Vertices in used faces take their first face's component; unused ones stay out.
  std::vector<int> vertex_component(nv, -1);
  for (std::size_t f = 0; f < nf; ++f)
    for (int v : mesh.triangles[f])
      if (vertex_component[v] < 0) vertex_component[v] = component[f];
  const BoundingBox box = bounding_box(mesh.positions);
  double area = 0;
  for (const auto& t : mesh.triangles)
    area += 0.5 * (mesh.positions[t[1]] - mesh.positions[t[0]]).cross(mesh.positions[t[2]] - mesh.positions[t[0]]).norm();
  const double extent = (box.hi - box.lo).maxCoeff();
  // A surface cut by cells of size h has about A / h² of them, and twice as
  // many triangles as vertices: start there, then correct by the count seen.
  double h = std::sqrt(2.0 * area / double(std::max<std::size_t>(target_faces, 1)));
  h = std::max({h, extent / double(kMaxCells), std::numeric_limits<double>::min()});
  std::vector<CellKey> keys;
  std::vector<int> cell_of;
  int cells = 0;
  for (int attempt = 0; attempt < 4; ++attempt) {
    cells = assign_cells(mesh, vertex_component, box.lo, h, keys, cell_of);
    const double faces = 2.0 * cells;
    const double ratio = faces / double(target_faces);
    if (ratio > 0.8 && ratio < 1.25) break;
    h = std::max(h * std::sqrt(ratio), extent / double(kMaxCells));
  }
  out.cell_size = h;

  // Quadric of each cell: Σ area · (n·x − d)² over the faces at its vertices.
  struct Quadric {
    Eigen::Matrix3d a = Eigen::Matrix3d::Zero();
    Eigen::Vector3d b = Eigen::Vector3d::Zero();
    Eigen::Vector3d sum = Eigen::Vector3d::Zero();
    int count = 0;
  };
  std::vector<Quadric> q(cells);
  const Eigen::Vector3d centre = 0.5 * (box.lo + box.hi);  // precision: moments about the centre
  for (std::size_t v = 0; v < nv; ++v)
    if (vertex_component[v] >= 0) {
      q[cell_of[v]].sum += mesh.positions[v] - centre;
      ++q[cell_of[v]].count;
    }
  for (std::size_t f = 0; f < nf; ++f) {
    const auto& t = mesh.triangles[f];
    const Eigen::Vector3d p0 = mesh.positions[t[0]] - centre;
    const Eigen::Vector3d n2 = (mesh.positions[t[1]] - mesh.positions[t[0]]).cross(mesh.positions[t[2]] - mesh.positions[t[0]]);
    const double twice_area = n2.norm();
    if (!(twice_area > 0)) continue;
    const Eigen::Vector3d n = n2 / twice_area;
    const double w = 0.5 * twice_area, d = n.dot(p0);
    const Eigen::Matrix3d nn = w * n * n.transpose();
    for (int v : t) {
      Quadric& c = q[cell_of[v]];
      c.a += nn;
      c.b += w * d * n;
    }
  }
  // Representative: the quadric's minimiser nearest the cell's mean, with
  // directions of small curvature of the quadric left at the mean (a flat
  // cell keeps its mean in the plane, an edge cell moves onto the edge).
  std::vector<Eigen::Vector3d> rep(cells);
  tbb::parallel_for(0, cells, [&](int c) {
    const Quadric& k = q[c];
    const Eigen::Vector3d mean = k.sum / std::max(1, k.count);
    Eigen::Vector3d x = mean;
    if (k.a.trace() > 0) {
      Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> eig(k.a);
      const Eigen::Vector3d r = k.b - k.a * mean;
      const double top = eig.eigenvalues().maxCoeff();
      for (int i = 0; i < 3; ++i)
        if (eig.eigenvalues()[i] > 1e-3 * top) {
          const Eigen::Vector3d u = eig.eigenvectors().col(i);
          x += u * (u.dot(r) / eig.eigenvalues()[i]);
        }
      // A vertex pulled far out of its cell (nearly parallel planes) stays at the mean.
      if (!x.allFinite() || (x - mean).norm() > 1.5 * h) x = mean;
    }
    rep[c] = x + centre;
  });

  // Triangles over three cells, each unordered triple once (the first face's orientation).
  struct Candidate {
    std::array<int, 3> sorted;
    int face;
    bool operator<(const Candidate& o) const { return sorted < o.sorted || (sorted == o.sorted && face < o.face); }
  };
  std::vector<Candidate> candidates;
  candidates.reserve(nf / 4 + 16);
  for (std::size_t f = 0; f < nf; ++f) {
    const auto& t = mesh.triangles[f];
    std::array<int, 3> c{cell_of[t[0]], cell_of[t[1]], cell_of[t[2]]};
    if (c[0] == c[1] || c[1] == c[2] || c[0] == c[2]) continue;
    std::sort(c.begin(), c.end());
    candidates.push_back({c, static_cast<int>(f)});
  }
  std::sort(candidates.begin(), candidates.end());
  std::vector<int> kept;
  for (std::size_t j = 0; j < candidates.size(); ++j)
    if (j == 0 || candidates[j].sorted != candidates[j - 1].sorted) kept.push_back(candidates[j].face);
  std::sort(kept.begin(), kept.end());
  // Only the cells that hold a kept triangle become vertices.
  std::vector<int> vertex_of(cells, -1);
  for (int f : kept) {
    std::array<int, 3> tri;
    for (int i = 0; i < 3; ++i) {
      const int c = cell_of[mesh.triangles[f][i]];
      if (vertex_of[c] < 0) {
        vertex_of[c] = static_cast<int>(out.mesh.positions.size());
        out.mesh.positions.push_back(rep[c]);
      }
      tri[i] = vertex_of[c];
    }
    out.mesh.triangles.push_back(tri);
    out.source_face.push_back(f);
  }
  return out;
}

}  // namespace hvsa::detail
