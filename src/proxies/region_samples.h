// The barycentres, normals and areas of a region's faces with area, the
// input of the closed-form starts of the curved fits, and the region's RMS
// size, the scale of their bounds.
#pragma once
#include <Eigen/Core>
#include <cmath>
#include <span>
#include <vector>

#include "mesh/face_data.h"

namespace hvsa::detail {

/// RMS distance of points g (weights w > 0) to their weighted centroid.
inline double rms_size(const std::vector<Eigen::Vector3d>& g, const std::vector<double>& w) {
  Eigen::Vector3d centroid = Eigen::Vector3d::Zero();
  double wsum = 0;
  for (std::size_t i = 0; i < g.size(); ++i) centroid += w[i] * g[i], wsum += w[i];
  centroid /= wsum;
  double spread2 = 0;
  for (std::size_t i = 0; i < g.size(); ++i) spread2 += w[i] * (g[i] - centroid).squaredNorm();
  return std::sqrt(spread2 / wsum);
}

struct RegionSamples {
  std::vector<Eigen::Vector3d> point;   ///< barycentres
  std::vector<Eigen::Vector3d> normal;  ///< unit face normals
  std::vector<double> weight;           ///< areas (> 0)
  double total_weight = 0;

  RegionSamples(const FaceData& d, std::span<const int> faces) {
    point.reserve(faces.size()), normal.reserve(faces.size()), weight.reserve(faces.size());
    for (int f : faces) {
      if (!(d.area[f] > 0)) continue;
      point.push_back(d.barycenter[f]);
      normal.push_back(d.normal[f]);
      weight.push_back(d.area[f]);
      total_weight += d.area[f];
    }
  }
  std::size_t size() const { return point.size(); }
  Eigen::Vector3d centroid() const {
    Eigen::Vector3d c = Eigen::Vector3d::Zero();
    for (std::size_t i = 0; i < size(); ++i) c += weight[i] * point[i];
    return c / total_weight;
  }
};

}  // namespace hvsa::detail
