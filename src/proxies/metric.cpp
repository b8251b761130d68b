#include "proxies/metric.h"

namespace hvsa {

double l2_error(const Proxy& proxy, const Eigen::Vector3d& a, const Eigen::Vector3d& b,
                const Eigen::Vector3d& c, double area) {
  return l2_error_from_distances(signed_distance(proxy, a), signed_distance(proxy, b),
                                 signed_distance(proxy, c), area);
}

double l21_error(const Proxy& proxy, const Eigen::Vector3d& face_normal,
                 const Eigen::Vector3d& barycenter, double area, bool flip) {
  Eigen::Vector3d n = normal_at(proxy, barycenter);
  if (flip) n = -n;
  return (face_normal - n).squaredNorm() * area;
}

double l2_energy(const FaceData& d, std::span<const int> face_ids, const Proxy& proxy) {
  double e = 0;
  for (int f : face_ids) {
    const auto& t = d.triangles[f];
    e += l2_error(proxy, d.positions[t[0]], d.positions[t[1]], d.positions[t[2]], d.area[f]);
  }
  return e;
}

}  // namespace hvsa
