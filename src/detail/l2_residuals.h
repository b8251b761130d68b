// Eq. (1) as a sum of squares, so that Levenberg–Marquardt minimises exactly
// the L2 energy the fit is judged by: per face (1/6)|T| dᵀMd with M =
// [[1,½,½],[½,1,½],[½,½,1]] and d the signed distances of its corners
// (= Σ of three squared residuals √(|T|/6)·Lᵀd, M = LLᵀ). With D = ∂d/∂x
// (3×N) the face adds (|T|/6) DᵀMD to JᵀJ and (|T|/6) DᵀMd to Jᵀr.
#pragma once
#include <Eigen/Core>
#include <span>
#include <vector>

#include "hvsa/face_data.h"

namespace hvsa::detail {

struct L2Residuals {
  std::vector<Eigen::Vector3d> corners;  ///< 3 per face
  std::vector<double> weight;            ///< |T|/6 per face

  L2Residuals(const FaceData& d, std::span<const int> faces) {
    corners.reserve(3 * faces.size());
    weight.reserve(faces.size());
    for (int f : faces) {
      if (!(d.area[f] > 0)) continue;
      for (int v : d.triangles[f]) corners.push_back(d.positions[v]);
      weight.push_back(d.area[f] / 6.0);
    }
  }
  int count() const { return static_cast<int>(corners.size()); }

  /// Σ eq. (1) for a signed distance function `distance(p, grad)`, which
  /// returns d(p) and, when grad is not null, sets *grad = ∂d/∂x (1×N);
  /// JᵀJ and Jᵀr are accumulated when not null.
  template <int N, class Distance>
  double evaluate(Distance&& distance, Eigen::Matrix<double, N, N>* JtJ,
                  Eigen::Matrix<double, N, 1>* Jtr) const {
    using Row = Eigen::Matrix<double, 1, N>;
    const bool jacobian = JtJ != nullptr;
    if (jacobian) JtJ->setZero(), Jtr->setZero();
    double cost = 0;
    Row grad[3];
    for (std::size_t i = 0; i < weight.size(); ++i) {
      double dd[3];
      for (int c = 0; c < 3; ++c) dd[c] = distance(corners[3 * i + c], jacobian ? &grad[c] : nullptr);
      // M d: (M d)_c = d_c + ½ (sum − d_c).
      const double sum = dd[0] + dd[1] + dd[2];
      double md[3];
      for (int c = 0; c < 3; ++c) md[c] = 0.5 * (dd[c] + sum);
      const double w = weight[i];
      cost += w * (dd[0] * md[0] + dd[1] * md[1] + dd[2] * md[2]);
      if (jacobian) {
        // M D, row by row the same way.
        const Row gsum = grad[0] + grad[1] + grad[2];
        for (int c = 0; c < 3; ++c) {
          const Row mg = 0.5 * (grad[c] + gsum);
          JtJ->noalias() += w * grad[c].transpose() * mg;
          Jtr->noalias() += w * md[c] * grad[c].transpose();
        }
      }
    }
    return cost;
  }
};

}  // namespace hvsa::detail
