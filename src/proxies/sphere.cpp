#include <cmath>
#include <vector>

#include "proxies/l2_residuals.h"
#include "proxies/levenberg_marquardt.h"
#include "proxies/pratt.h"
#include "proxies/sphere.h"
#include "proxies/metric.h"

namespace hvsa {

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
  if (options.refine) s = detail::refine_sphere(d, face_ids, s);
  return s;
}

namespace detail {

Sphere refine_sphere(const FaceData& d, std::span<const int> face_ids, const Sphere& start) {
  // Parameters: centre offset in units of r0, log radius ratio.
  const double r0 = start.radius;
  const Eigen::Vector3d c0 = start.center;
  const L2Residuals l2(d, face_ids);
  using Vec = Eigen::Matrix<double, 4, 1>;
  auto problem = [&](const Vec& x, Eigen::Matrix4d* JtJ, Vec* Jtr) {
    const Eigen::Vector3d c = c0 + r0 * x.head<3>();
    const double rad = r0 * std::exp(x(3));
    return l2.evaluate<4>(
        [&](const Eigen::Vector3d& p, Eigen::Matrix<double, 1, 4>* grad) {
          const Eigen::Vector3d y = p - c;
          const double n = y.norm();
          if (grad) {
            if (n > 0) grad->head<3>() = (-r0 / n) * y.transpose();
            else grad->head<3>().setZero();
            (*grad)(3) = -rad;
          }
          return n - rad;
        },
        JtJ, Jtr);
  };
  const Vec x = levenberg_marquardt<4>(problem, Vec::Zero());
  const Sphere refined{c0 + r0 * x.head<3>(), r0 * std::exp(x(3))};
  if (refined.center.allFinite() && std::isfinite(refined.radius) && refined.radius > 0)
    return refined;  // LM never returns a worse point than its start
  return start;
}

}  // namespace detail
}  // namespace hvsa
