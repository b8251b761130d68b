// Eq. (1) as a least-squares problem, so that Levenberg–Marquardt minimises
// exactly the L2 energy the fit is judged by. Per face (|T|/6) dᵀMd with
// M = [[1,½,½],[½,1,½],[½,½,1]] = ½(I + 11ᵀ) and d the signed distances of
// its corners, so Σ_T (|T|/6) dᵀMd = ½ Σ_v W_v d_v² + ½ Σ_T (|T|/6)(Σ_c d_c)²
// with W_v = Σ_{T∋v} |T|/6: each vertex's distance (and its derivative
// g_v = ∂d_v/∂x) is computed once, not once per face around it, and the
// normal equations are JᵀJ = ½ Σ_v W_v g_v g_vᵀ + ½ Σ_T (|T|/6) s_T s_Tᵀ,
// Jᵀr = ½ Σ_v W_v d_v g_v + ½ Σ_T (|T|/6)(Σ_c d_c) s_T, s_T = Σ_c g_c.
#pragma once
#include <Eigen/Core>
#include <array>
#include <span>
#include <vector>

#include "mesh/face_data.h"

namespace hvsa::detail {

struct L2Residuals {
  std::vector<Eigen::Vector3d> points;      ///< the vertices of faces with area
  std::vector<double> vertex_weight;        ///< W_v
  std::vector<std::array<int, 3>> corners;  ///< per face with area, indices into points
  std::vector<double> face_weight;          ///< |T|/6
  mutable std::vector<double> dist;         ///< work space, per point

  L2Residuals(const FaceData& d, std::span<const int> faces) {
    // Local vertex numbers through a per-thread table over the mesh's
    // vertices, reset after use (O(region), not O(mesh), per fit).
    thread_local std::vector<int> local;
    if (local.size() < d.positions.size()) local.assign(d.positions.size(), -1);
    std::vector<int> touched;
    corners.reserve(faces.size());
    face_weight.reserve(faces.size());
    for (int f : faces) {
      if (!(d.area[f] > 0)) continue;
      std::array<int, 3> c;
      const double w = d.area[f] / 6.0;
      for (int k = 0; k < 3; ++k) {
        const int v = d.triangles[f][k];
        if (local[v] < 0) {
          local[v] = static_cast<int>(points.size());
          touched.push_back(v);
          points.push_back(d.positions[v]);
          vertex_weight.push_back(0.0);
        }
        c[k] = local[v];
        vertex_weight[c[k]] += w;
      }
      corners.push_back(c);
      face_weight.push_back(w);
    }
    for (int v : touched) local[v] = -1;
    dist.resize(points.size());
  }

  /// Σ eq. (1) for a signed distance function `distance(p, grad)`, which
  /// returns d(p) and, when grad is not null, sets *grad = ∂d/∂x (1×N);
  /// JᵀJ and Jᵀr are set when not null.
  template <int N, class Distance>
  double evaluate(Distance&& distance, Eigen::Matrix<double, N, N>* JtJ,
                  Eigen::Matrix<double, N, 1>* Jtr) const {
    using Row = Eigen::Matrix<double, 1, N>;
    const bool jacobian = JtJ != nullptr;
    double cost = 0;
    if (!jacobian) {
      for (std::size_t v = 0; v < points.size(); ++v) {
        dist[v] = distance(points[v], nullptr);
        cost += vertex_weight[v] * dist[v] * dist[v];
      }
      for (std::size_t i = 0; i < corners.size(); ++i) {
        const auto& c = corners[i];
        const double sum = dist[c[0]] + dist[c[1]] + dist[c[2]];
        cost += face_weight[i] * sum * sum;
      }
      return 0.5 * cost;
    }
    Eigen::Matrix<double, N, N> A = Eigen::Matrix<double, N, N>::Zero();
    Eigen::Matrix<double, N, 1> b = Eigen::Matrix<double, N, 1>::Zero();
    std::vector<Eigen::Matrix<double, N, 1>> grad(points.size());
    for (std::size_t v = 0; v < points.size(); ++v) {
      Row g;
      dist[v] = distance(points[v], &g);
      grad[v] = g.transpose();
      const double w = vertex_weight[v];
      cost += w * dist[v] * dist[v];
      A.noalias() += w * g.transpose() * g;
      b.noalias() += (w * dist[v]) * g.transpose();
    }
    for (std::size_t i = 0; i < corners.size(); ++i) {
      const auto& c = corners[i];
      const double sum = dist[c[0]] + dist[c[1]] + dist[c[2]];
      const Eigen::Matrix<double, N, 1> s = grad[c[0]] + grad[c[1]] + grad[c[2]];
      const double w = face_weight[i];
      cost += w * sum * sum;
      A.noalias() += w * s * s.transpose();
      b.noalias() += (w * sum) * s;
    }
    *JtJ = 0.5 * A;
    *Jtr = 0.5 * b;
    return 0.5 * cost;
  }
};

}  // namespace hvsa::detail
