// Eq. (1) as a sum of squares, so that Levenberg–Marquardt minimises exactly
// the L2 energy the fit is judged by: (1/6)|T| dᵀMd with M = [[1,½,½],[½,1,½],
// [½,½,1]] = LLᵀ gives three residuals √(|T|/6)·Lᵀd per face, d the signed
// distances of its corners.
#pragma once
#include <Eigen/Cholesky>
#include <Eigen/Core>
#include <cmath>
#include <span>
#include <vector>

#include "hvsa/face_data.h"

namespace hvsa::detail {

struct L2Residuals {
  std::vector<Eigen::Vector3d> corners;  ///< 3 per face
  std::vector<double> scale;             ///< √(|T|/6) per face
  Eigen::Matrix3d Lt;

  L2Residuals(const FaceData& d, std::span<const int> faces) {
    Eigen::Matrix3d M;
    M << 1, 0.5, 0.5, 0.5, 1, 0.5, 0.5, 0.5, 1;
    Lt = M.llt().matrixL().transpose();
    for (int f : faces) {
      if (!(d.area[f] > 0)) continue;
      for (int v : d.triangles[f]) corners.push_back(d.positions[v]);
      scale.push_back(std::sqrt(d.area[f] / 6.0));
    }
  }
  int count() const { return static_cast<int>(corners.size()); }

  /// Fills r (size count()) from a signed distance function.
  template <class Distance>
  void evaluate(Distance&& distance, Eigen::VectorXd& r) const {
    for (std::size_t i = 0; i < scale.size(); ++i) {
      const Eigen::Vector3d dd(distance(corners[3 * i]), distance(corners[3 * i + 1]),
                               distance(corners[3 * i + 2]));
      r.segment<3>(3 * i) = scale[i] * (Lt * dd);
    }
  }
};

}  // namespace hvsa::detail
