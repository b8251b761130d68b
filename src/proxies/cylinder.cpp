#include <Eigen/Eigenvalues>
#include <cmath>
#include <vector>

#include "proxies/l2_residuals.h"
#include "proxies/axis_tilt.h"
#include "proxies/levenberg_marquardt.h"
#include "proxies/pratt.h"
#include "proxies/region_samples.h"
#include "proxies/cylinder.h"
#include "proxies/metric.h"

namespace hvsa {
namespace {

// Robust mean of unoriented directions: principal eigenvector of Σ w γγᵀ,
// recomputed without the directions more than 30° off; returns the spread
// 1 − λ_max / trace.
constexpr double kCos30 = 0.86602540378443865;  // cos(30°)

bool mean_direction(const std::vector<Eigen::Vector3d>& dirs, const std::vector<double>& w,
                    Eigen::Vector3d& mean, double& spread) {
  Eigen::Vector3d current = Eigen::Vector3d::Zero();
  for (int pass = 0; pass < 2; ++pass) {
    Eigen::Matrix3d S = Eigen::Matrix3d::Zero();
    for (std::size_t i = 0; i < dirs.size(); ++i) {
      if (pass == 1 && std::abs(dirs[i].dot(current)) < kCos30) continue;
      S += w[i] * dirs[i] * dirs[i].transpose();
    }
    const double trace = S.trace();
    if (!(trace > 0)) return false;
    Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> es(S);
    current = es.eigenvectors().col(2);
    if (pass == 0) spread = 1.0 - es.eigenvalues()(2) / trace;  // spread of all directions
  }
  mean = current;
  return true;
}

Cylinder refine_cylinder(Cylinder c, const detail::L2Residuals& l2);

// Circle fit in the plane ⟂ axis (no refinement).
std::optional<Cylinder> cylinder_for_axis(const std::vector<Eigen::Vector3d>& g,
                                          const std::vector<double>& w, const Eigen::Vector3d& axis,
                                          const FitOptions& options) {
  const Eigen::Vector3d u = axis.unitOrthogonal(), v = axis.cross(u);
  Eigen::Vector3d centroid = Eigen::Vector3d::Zero();
  double wsum = 0;
  for (std::size_t i = 0; i < g.size(); ++i) centroid += w[i] * g[i], wsum += w[i];
  if (!(wsum > 0)) return std::nullopt;
  centroid /= wsum;
  std::vector<Eigen::Vector2d> q(g.size());
  for (std::size_t i = 0; i < g.size(); ++i) {
    const Eigen::Vector3d x = g[i] - centroid;
    q[i] = Eigen::Vector2d(x.dot(u), x.dot(v));
  }
  const auto circle = detail::pratt_fit<2>(std::span<const Eigen::Vector2d>(q),
                                           std::span<const double>(w), options.max_radius_ratio);
  if (!circle) return std::nullopt;
  // The bound is relative to the full 3D size of the region, not only its
  // cross-section: a long thin strip of a big cylinder is still a cylinder.
  return Cylinder{centroid + circle->center.x() * u + circle->center.y() * v, axis, circle->radius};
}

// Levenberg–Marquardt on eq. (1) from a starting cylinder.
Cylinder refine_cylinder(Cylinder c, const detail::L2Residuals& l2) {
  const detail::AxisTilt tilt(c.axis);
  const Eigen::Vector3d &u = tilt.u, &v = tilt.v;
  const double r0 = c.radius;
  const Eigen::Vector3d p0 = c.point;
  // x = (axis tilt along u, v; point shift along u, v in units of r0; log radius ratio).
  auto unpack = [&](const Eigen::Matrix<double, 5, 1>& x) {
    const Eigen::Vector3d a = tilt.axis(x(0), x(1));
    return Cylinder{p0 + r0 * (x(2) * u + x(3) * v), a, r0 * std::exp(x(4))};
  };
  using Vec = Eigen::Matrix<double, 5, 1>;
  auto problem = [&](const Vec& x, Eigen::Matrix<double, 5, 5>* JtJ, Vec* Jtr) {
    double blen;
    const Eigen::Vector3d a = tilt.axis(x(0), x(1), blen), point = p0 + r0 * (x(2) * u + x(3) * v);
    const double rad = r0 * std::exp(x(4));
    return l2.evaluate<5>(
        [&](const Eigen::Vector3d& p, Eigen::Matrix<double, 1, 5>* grad) {
          const detail::AxialPoint q(a, point, p);
          const double along = q.h, n = q.rho;
          if (grad) {
            if (n > 0) {
              // d = |w| − r, w = y − a(a·y): ∂d/∂a = −(a·y) ŵ (ŵ ⟂ a),
              // ∂a/∂x₀ = (I − aaᵀ)u/|b|, ∂d/∂point = −ŵ.
              const Eigen::Vector3d wh = q.w / n;
              const double wu = wh.dot(u), wv = wh.dot(v);
              *grad << -along * wu / blen, -along * wv / blen, -r0 * wu, -r0 * wv, -rad;
            } else {
              *grad << 0, 0, 0, 0, -rad;
            }
          }
          return n - rad;
        },
        JtJ, Jtr);
  };
  const Vec x = detail::levenberg_marquardt<5>(problem, Vec::Zero());
  const Cylinder refined = unpack(x);
  if (refined.point.allFinite() && refined.axis.allFinite() && std::isfinite(refined.radius) &&
      refined.radius > 0)
    c = refined;
  return c;
}

}  // namespace

std::optional<Cylinder> fit_cylinder(const FaceData& d, std::span<const int> face_ids,
                                     std::span<const Eigen::Vector3d> least_curvature,
                                     const FitOptions& options) {
  std::vector<Eigen::Vector3d> g;
  std::vector<double> w;
  Eigen::Matrix3d normal_cov = Eigen::Matrix3d::Zero();
  for (int f : face_ids) {
    if (!(d.area[f] > 0)) continue;
    g.push_back(d.barycenter[f]);
    w.push_back(d.area[f]);
    normal_cov += d.area[f] * d.normal[f] * d.normal[f].transpose();
  }
  if (g.size() < 5) return std::nullopt;
  // RMS size of the region, for the radius bound.
  const double size = detail::rms_size(g, w);
  if (!(size > 0)) return std::nullopt;

  std::vector<Eigen::Vector3d> axes;
  // (1) Paper: robust mean of the least-curvature directions at the region's vertices.
  if (!least_curvature.empty()) {
    std::vector<Eigen::Vector3d> dirs;
    std::vector<double> dw;
    for (int f : face_ids)
      for (int vtx : d.triangles[f]) {
        const Eigen::Vector3d& dir = least_curvature[vtx];
        if (dir.squaredNorm() > 0.5) dirs.push_back(dir), dw.push_back(d.area[f]);
      }
    Eigen::Vector3d mean;
    double spread = 1;
    if (!dirs.empty() && mean_direction(dirs, dw, mean, spread) && spread <= options.max_axis_spread)
      axes.push_back(mean);
  }
  // (2) Beyond the paper: normals of a cylinder are ⟂ its axis.
  Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> es(normal_cov);
  const double tr = normal_cov.trace();
  if (tr > 0 && es.eigenvalues()(1) > 1e-8 * tr) axes.push_back(es.eigenvectors().col(0));

  // Candidates compared before refinement; only the best is refined.
  std::optional<Cylinder> best;
  double best_energy = std::numeric_limits<double>::infinity();
  for (const auto& axis : axes) {
    auto c = cylinder_for_axis(g, w, axis.normalized(), options);
    if (!c || c->radius > options.max_radius_ratio * size) continue;
    const double e = l2_energy(d, face_ids, *c);
    if (e < best_energy) best_energy = e, best = c;
  }
  if (best && options.refine) best = detail::refine_cylinder(d, face_ids, *best, options);
  return best;
}

namespace detail {

Cylinder refine_cylinder(const FaceData& d, std::span<const int> face_ids, const Cylinder& start,
                         const FitOptions& options) {
  std::vector<Eigen::Vector3d> g;
  std::vector<double> w;
  for (int f : face_ids)
    if (d.area[f] > 0) g.push_back(d.barycenter[f]), w.push_back(d.area[f]);
  if (g.empty()) return start;
  const double size = detail::rms_size(g, w);
  const L2Residuals l2(d, face_ids);
  const Cylinder refined = hvsa::refine_cylinder(start, l2);
  return refined.radius <= options.max_radius_ratio * size ? refined : start;
}

}  // namespace detail
}  // namespace hvsa
