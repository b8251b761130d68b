// The invariants of a variational partition (hvsa::Result), written down once
// and checked by expect_partition_invariants(). Every test that runs the
// partitioning engine calls it instead of checking pieces of it by hand.
//
// For a mesh M with #F triangles and a run with Options o (k = o.proxies):
//
//  I1  Every face is labelled: labels.size() == #F, every label in 0..k-1.
//  I2  Exactly k regions, ids contiguous: regions.size() == k,
//      regions[i].id == i, and every id 0..k-1 is the label of >= 1 face
//      (no empty region).
//  I3  Region face lists agree with the labels: regions[i].faces is the
//      ascending list of the faces f with labels[f] == i, and regions[i].area
//      is the sum of their areas.
//  I4  Each region is connected, where two faces are adjacent when they share
//      an edge {u, v} with u != v (the engine's face adjacency,
//      src/adjacency.cpp: a collapsed edge of a degenerate face joins
//      nothing; at a non-manifold edge every pair of its faces is adjacent).
//      Exception: faces of a connected component of zero total area are never
//      seeded and take the proxy of least error wherever it is (flooding,
//      src/partition.cpp), so they are left out of this check. Zero-area faces
//      inside a component with area are flooded like any other and count.
//      Faces cut from one input polygon (Mesh::source_face) share one label.
//  I5  Energies: each regions[i].energy is the sum over its faces of the
//      metric (hvsa/metric.h, eq. 1 or 2) against regions[i].proxy (with
//      regions[i].normal_flipped for L2,1), recomputed here in input
//      coordinates; Result::energy is the sum of the region energies; all
//      finite. The recomputation is independent of the engine's cached
//      per-face errors and local frame, so the tolerance is relative
//      (1e-8 of the total) plus rounding of the coordinates' magnitude.
//  I6  Proxies are fitted to the final labels: a plane proxy has no more
//      energy than the optimal plane of its region under the metric (the
//      engine's plane, HybridVsa::result()) or under L2 (the plane polished
//      by distance that approximate() delivers), computed here in closed
//      form (L2,1: N = the normalised area-weighted mean normal, energy
//      2A - 2|sum a_f n_f|; L2: the smallest eigenvalue of the region's
//      covariance over the triangles' areas). Every proxy is valid
//      (is_valid: finite, radii > 0).
//
// Not invariants (and not checked here): that the energy is minimal, that
// Result::energy_history decreases (only new bests are recorded, so it does
// by construction).
#pragma once
#include <gtest/gtest.h>

#include <Eigen/Dense>
#include <algorithm>
#include <cmath>
#include <limits>
#include <map>
#include <numeric>
#include <vector>

#include "hvsa/approximate.h"
#include "hvsa/mesh.h"
#include "proxies/metric.h"
#include "hvsa/proxy.h"

namespace hvsa::test {

namespace invariants_detail {

inline double face_area(const Mesh& m, std::size_t f) {
  const auto& t = m.triangles[f];
  return 0.5 * (m.positions[t[1]] - m.positions[t[0]]).cross(m.positions[t[2]] - m.positions[t[0]]).norm();
}

inline Eigen::Vector3d face_normal(const Mesh& m, std::size_t f) {
  const auto& t = m.triangles[f];
  const Eigen::Vector3d n =
      (m.positions[t[1]] - m.positions[t[0]]).cross(m.positions[t[2]] - m.positions[t[0]]);
  const double len = n.norm();
  return len > 0 ? Eigen::Vector3d(n / len) : Eigen::Vector3d::Zero();
}

/// Union-find over the engine's adjacency (shared edges with distinct ends).
struct Components {
  std::vector<int> parent;
  explicit Components(std::size_t n) : parent(n) { std::iota(parent.begin(), parent.end(), 0); }
  int find(int x) {
    while (parent[x] != x) x = parent[x] = parent[parent[x]];
    return x;
  }
  void join(int a, int b) { parent[find(a)] = find(b); }
};

/// Faces sharing each undirected edge {u, v}, u != v.
inline std::map<std::pair<int, int>, std::vector<int>> edge_faces(const Mesh& mesh) {
  std::map<std::pair<int, int>, std::vector<int>> edges;
  for (std::size_t f = 0; f < mesh.num_faces(); ++f)
    for (int k = 0; k < 3; ++k) {
      const int u = mesh.triangles[f][k], v = mesh.triangles[f][(k + 1) % 3];
      if (u != v) edges[{std::min(u, v), std::max(u, v)}].push_back(int(f));
    }
  return edges;
}

}  // namespace invariants_detail

/// I4 alone: the faces of every region that lie in components of positive
/// area form one edge-connected piece. Returns the first offending region, or -1.
inline int disconnected_region(const Mesh& mesh, const std::vector<int>& labels) {
  using namespace invariants_detail;
  const std::size_t nf = mesh.num_faces();
  const auto edges = edge_faces(mesh);
  Components whole(nf), within(nf);
  for (const auto& [e, fs] : edges)
    for (std::size_t i = 0; i < fs.size(); ++i)
      for (std::size_t j = i + 1; j < fs.size(); ++j) {
        whole.join(fs[i], fs[j]);
        if (labels[fs[i]] == labels[fs[j]]) within.join(fs[i], fs[j]);
      }
  std::map<int, double> component_area;
  for (std::size_t f = 0; f < nf; ++f) component_area[whole.find(int(f))] += face_area(mesh, f);
  std::map<int, int> root_of_region;
  for (std::size_t f = 0; f < nf; ++f) {
    if (!(component_area[whole.find(int(f))] > 0)) continue;
    const auto [it, inserted] = root_of_region.emplace(labels[f], within.find(int(f)));
    if (!inserted && it->second != within.find(int(f))) return labels[f];
  }
  return -1;
}

/// L2 energy (eq. 1) of `faces` against `proxy`, from the mesh itself.
inline double l2_energy_of(const Mesh& mesh, const std::vector<int>& faces, const Proxy& proxy) {
  double e = 0;
  for (int f : faces) {
    const auto& t = mesh.triangles[f];
    e += l2_error(proxy, mesh.positions[t[0]], mesh.positions[t[1]], mesh.positions[t[2]],
                  invariants_detail::face_area(mesh, f));
  }
  return e;
}

/// Energy of the optimal plane of `faces` under `metric` (closed form, I6).
inline double best_plane_energy(const Mesh& mesh, const std::vector<int>& faces, Metric metric,
                                const Eigen::Vector3d& centre) {
  using namespace invariants_detail;
  if (metric == Metric::L21) {
    double area = 0;
    Eigen::Vector3d sum = Eigen::Vector3d::Zero();
    for (int f : faces) {
      const double a = face_area(mesh, f);
      area += a;
      sum += a * face_normal(mesh, f);
    }
    return std::max(0.0, 2 * area - 2 * sum.norm());
  }
  // ∫_T x xᵀ dA = |T|/12 (Σ v vᵀ + s sᵀ), s = Σ v, about `centre`.
  double area = 0;
  Eigen::Vector3d first = Eigen::Vector3d::Zero();
  Eigen::Matrix3d second = Eigen::Matrix3d::Zero();
  for (int f : faces) {
    const double a = face_area(mesh, f);
    if (!(a > 0)) continue;
    const auto& t = mesh.triangles[f];
    Eigen::Vector3d v[3], s = Eigen::Vector3d::Zero();
    for (int i = 0; i < 3; ++i) s += (v[i] = mesh.positions[t[i]] - centre);
    area += a;
    first += a * s / 3.0;
    Eigen::Matrix3d m = s * s.transpose();
    for (const auto& x : v) m += x * x.transpose();
    second += a / 12.0 * m;
  }
  if (!(area > 0)) return 0;
  const Eigen::Vector3d c = first / area;
  const Eigen::Matrix3d cov = second - area * c * c.transpose();
  Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> eig(cov, Eigen::EigenvaluesOnly);
  return std::max(0.0, eig.eigenvalues()(0));
}

/// Checks I1-I6 for the result of a run with `options` on `mesh`.
inline void expect_partition_invariants(const Mesh& mesh, const Result& r, const Options& options) {
  using namespace invariants_detail;
  const int k = options.proxies;
  const std::size_t nf = mesh.num_faces();
  // I1
  ASSERT_EQ(r.labels.size(), nf) << "I1: every face labelled";
  for (std::size_t f = 0; f < nf; ++f)
    ASSERT_TRUE(r.labels[f] >= 0 && r.labels[f] < k) << "I1: face " << f << " label " << r.labels[f];
  // I2
  ASSERT_EQ(int(r.regions.size()), k) << "I2: exactly k regions";
  std::vector<std::vector<int>> faces_of(k);
  for (std::size_t f = 0; f < nf; ++f) faces_of[r.labels[f]].push_back(int(f));
  for (int i = 0; i < k; ++i) {
    EXPECT_EQ(r.regions[i].id, i) << "I2: ids contiguous";
    EXPECT_FALSE(faces_of[i].empty()) << "I2: region " << i << " labels no face";
  }
  // I3
  for (int i = 0; i < k; ++i) {
    EXPECT_EQ(r.regions[i].faces, faces_of[i]) << "I3: region " << i << " face list vs labels";
    double area = 0;
    for (int f : faces_of[i]) area += face_area(mesh, f);
    EXPECT_NEAR(r.regions[i].area, area, 1e-9 * std::max(1.0, area)) << "I3: region " << i << " area";
  }
  // I4
  EXPECT_EQ(disconnected_region(mesh, r.labels), -1) << "I4: a region is not edge-connected";
  if (!mesh.source_face.empty()) {
    std::map<int, int> label_of_polygon;
    for (std::size_t f = 0; f < nf; ++f) {
      const auto [it, inserted] = label_of_polygon.emplace(mesh.source_face[f], r.labels[f]);
      EXPECT_EQ(it->second, r.labels[f]) << "I4: polygon " << mesh.source_face[f] << " split";
    }
  }
  // I5
  ASSERT_TRUE(std::isfinite(r.energy)) << "I5";
  const double diag = bounding_box_diagonal(mesh);
  double magnitude = 0;  // of the coordinates: the recomputation's rounding
  for (const auto& p : mesh.positions) magnitude = std::max(magnitude, p.cwiseAbs().maxCoeff());
  double sum = 0, total_area = 0;
  for (std::size_t f = 0; f < nf; ++f) total_area += face_area(mesh, f);
  const double eps = std::numeric_limits<double>::epsilon();
  // Rounding of a recomputed energy under each metric.
  auto absolute_for = [&](Metric metric) {
    return metric == Metric::L2 ? 64 * eps * magnitude * std::max(diag, eps * magnitude) * total_area
                                : 64 * eps * total_area;
  };
  const double absolute = absolute_for(options.metric);
  for (int i = 0; i < k; ++i) {
    const Region& g = r.regions[i];
    ASSERT_TRUE(std::isfinite(g.energy)) << "I5: region " << i;
    EXPECT_TRUE(is_valid(g.proxy)) << "I6: region " << i << " " << type_name(g.proxy);
    double e = 0;
    for (int f : faces_of[i]) {
      const auto& t = mesh.triangles[f];
      const double a = face_area(mesh, f);
      if (options.metric == Metric::L21) {
        const Eigen::Vector3d b = (mesh.positions[t[0]] + mesh.positions[t[1]] + mesh.positions[t[2]]) / 3.0;
        e += l21_error(g.proxy, face_normal(mesh, f), b, a, g.normal_flipped);
      } else {
        e += l2_error(g.proxy, mesh.positions[t[0]], mesh.positions[t[1]], mesh.positions[t[2]], a);
      }
    }
    EXPECT_NEAR(g.energy, e, 1e-8 * std::max(r.energy, e) + absolute)
        << "I5: region " << i << " (" << type_name(g.proxy) << ") energy vs its faces' errors";
    sum += g.energy;
    // I6
    if (type_of(g.proxy) == ProxyType::Plane) {
      const Eigen::Vector3d centre = mesh.positions[mesh.triangles[faces_of[i][0]][0]];
      const double best = best_plane_energy(mesh, faces_of[i], options.metric, centre);
      const bool metric_best = g.energy <= best + 1e-8 * std::max(r.energy, best) + absolute;
      const double l2 = l2_energy_of(mesh, faces_of[i], g.proxy);
      const double best_l2 = best_plane_energy(mesh, faces_of[i], Metric::L2, centre);
      const bool l2_best = l2 <= best_l2 * (1 + 1e-8) + absolute_for(Metric::L2);
      EXPECT_TRUE(metric_best || l2_best) << "I6: region " << i << "'s plane is not fitted to its faces: energy "
                                          << g.energy << " (best plane " << best << "), L2 energy " << l2
                                          << " (best plane " << best_l2 << ")";
    }
  }
  EXPECT_NEAR(r.energy, sum, 1e-12 * std::abs(sum) + absolute) << "I5: energy vs region energies";
}

}  // namespace hvsa::test
