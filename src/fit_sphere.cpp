#include <cmath>
#include <vector>

#include "detail/l2_residuals.h"
#include "detail/levenberg_marquardt.h"
#include "detail/pratt.h"
#include "hvsa/fit.h"
#include "hvsa/metric.h"

namespace hvsa {

double l2_energy(const FaceData& d, std::span<const int> face_ids, const Proxy& proxy) {
  double e = 0;
  for (int f : face_ids) {
    const auto& t = d.triangles[f];
    e += l2_error(proxy, d.positions[t[0]], d.positions[t[1]], d.positions[t[2]], d.area[f]);
  }
  return e;
}

std::optional<Sphere> fit_sphere(const FaceData& d, std::span<const int> face_ids,
                                 const FitOptions& options) {
  std::vector<Eigen::Vector3d> points;
  std::vector<double> weights;
  points.reserve(face_ids.size());
  weights.reserve(face_ids.size());
  for (int f : face_ids) {
    points.push_back(d.barycenter[f]);
    weights.push_back(d.area[f]);
  }
  const auto fit = detail::pratt_fit<3>(std::span<const Eigen::Vector3d>(points),
                                        std::span<const double>(weights), options.max_radius_ratio);
  if (!fit) return std::nullopt;
  Sphere s{fit->center, fit->radius};
  if (options.refine) {
    // Parameters: centre offset in units of r0, log radius ratio.
    const double r0 = s.radius;
    const Eigen::Vector3d c0 = s.center;
    const detail::L2Residuals l2(d, face_ids);
    auto residuals = [&](const Eigen::VectorXd& x, Eigen::VectorXd& r) {
      const Eigen::Vector3d c = c0 + r0 * x.head<3>();
      const double rad = r0 * std::exp(x(3));
      l2.evaluate([&](const Eigen::Vector3d& p) { return (p - c).norm() - rad; }, r);
    };
    const Eigen::VectorXd x =
        detail::levenberg_marquardt(residuals, Eigen::VectorXd::Zero(4), l2.count());
    const Sphere refined{c0 + r0 * x.head<3>(), r0 * std::exp(x(3))};
    if (refined.center.allFinite() && std::isfinite(refined.radius) && refined.radius > 0)
      s = refined;  // LM never returns a worse point than its start
  }
  return s;
}

}  // namespace hvsa
