#include <Eigen/Cholesky>
#include <Eigen/Eigenvalues>
#include <algorithm>
#include <cmath>
#include <numeric>
#include <vector>

#include "detail/bspline.h"
#include "detail/pratt.h"
#include "hvsa/fit.h"

namespace hvsa {
namespace {

// Least-squares clamped quadratic B-spline through weighted points at given
// parameters, with the paper's end linearity constraints (weight ω) and a
// small second-difference smoothing that keeps control points without data
// determined. Returns false when the system is singular.
bool fit_curve(const std::vector<Eigen::Vector3d>& pts, const std::vector<double>& w,
               const std::vector<double>& t, int num_control, double end_weight,
               std::vector<Eigen::Vector3d>& control) {
  const int n = num_control;
  Eigen::MatrixXd AtA = Eigen::MatrixXd::Zero(n, n);
  Eigen::MatrixXd AtB = Eigen::MatrixXd::Zero(n, 3);
  double wsum = 0;
  for (std::size_t i = 0; i < pts.size(); ++i) {
    double b[3];
    const int j = detail::quadratic_basis(n, t[i], b);
    for (int a = 0; a < 3; ++a) {
      for (int c = 0; c < 3; ++c) AtA(j + a, j + c) += w[i] * b[a] * b[c];
      AtB.row(j + a) += w[i] * b[a] * pts[i].transpose();
    }
    wsum += w[i];
  }
  // ω² per constraint row relative to the data weight per control point.
  auto add_second_difference = [&](int j, double weight) {
    const double c[3] = {1, -2, 1};
    for (int a = 0; a < 3; ++a)
      for (int b = 0; b < 3; ++b) AtA(j + a, j + b) += weight * c[a] * c[b];
  };
  const double per_control = wsum / n;
  if (n >= 3) {
    add_second_difference(0, end_weight * per_control);
    add_second_difference(n - 3, end_weight * per_control);
  }
  for (int j = 1; j + 3 < n; ++j) add_second_difference(j, 1e-4 * per_control);
  Eigen::LDLT<Eigen::MatrixXd> ldlt(AtA);
  if (ldlt.info() != Eigen::Success) return false;
  const Eigen::MatrixXd P = ldlt.solve(AtB);
  if (!P.allFinite()) return false;
  control.resize(n);
  for (int j = 0; j < n; ++j) control[j] = P.row(j).transpose();
  return true;
}

// Parameters of the points as projections on their principal line, in [0,1].
std::vector<double> line_parameters(const std::vector<Eigen::Vector3d>& g, const std::vector<double>& w,
                                    const Eigen::Vector3d& centroid, const Eigen::Matrix3d& basis) {
  std::vector<double> t(g.size());
  double lo = INFINITY, hi = -INFINITY;
  for (std::size_t i = 0; i < g.size(); ++i) {
    t[i] = (g[i] - centroid).dot(basis.col(2));
    lo = std::min(lo, t[i]), hi = std::max(hi, t[i]);
  }
  (void)w;
  for (double& x : t) x = hi > lo ? (x - lo) / (hi - lo) : 0.5;
  return t;
}

// Parameters by angle around the centroid in the plane of the two principal
// directions, cut at the largest angular gap: for ring-shaped regions (a
// fillet around a boss), where a line projection folds the ring onto itself.
std::vector<double> angle_parameters(const std::vector<Eigen::Vector3d>& g,
                                     const Eigen::Vector3d& centroid, const Eigen::Matrix3d& basis) {
  const int n = static_cast<int>(g.size());
  std::vector<double> a(n);
  for (int i = 0; i < n; ++i) {
    const Eigen::Vector3d x = g[i] - centroid;
    a[i] = std::atan2(x.dot(basis.col(1)), x.dot(basis.col(2)));
  }
  std::vector<double> sorted = a;
  std::sort(sorted.begin(), sorted.end());
  double gap = sorted.front() + 2 * M_PI - sorted.back(), cut = sorted.front();
  for (int i = 1; i < n; ++i)
    if (sorted[i] - sorted[i - 1] > gap) gap = sorted[i] - sorted[i - 1], cut = sorted[i];
  const double span = 2 * M_PI - gap;
  std::vector<double> t(n);
  for (int i = 0; i < n; ++i) {
    double x = a[i] - cut;
    while (x < 0) x += 2 * M_PI;
    t[i] = span > 0 ? std::min(1.0, x / span) : 0.5;
  }
  return t;
}

double curve_residual(const std::vector<Eigen::Vector3d>& g, const std::vector<double>& w,
                      std::vector<double>& t, const std::vector<Eigen::Vector3d>& control) {
  // Corrected parameters: closest point on the curve, so that g − h(t) ⟂ h′(t).
  double e = 0;
  for (std::size_t i = 0; i < g.size(); ++i) {
    const auto c = detail::closest_on_extended_curve(control, g[i]);
    t[i] = std::clamp(c.t, 0.0, 1.0);
    e += w[i] * c.distance * c.distance;
  }
  return e;
}

}  // namespace

std::optional<Blend> fit_blend(const FaceData& d, std::span<const int> face_ids,
                               const FitOptions& options) {
  std::vector<Eigen::Vector3d> g;
  std::vector<double> w;
  for (int f : face_ids)
    if (d.area[f] > 0) g.push_back(d.barycenter[f]), w.push_back(d.area[f]);
  const int n = static_cast<int>(g.size());
  const int m = std::max(options.blend_window, 6);
  if (n < 2 * m) return std::nullopt;
  // Weights relative to their mean (areas may be tiny).
  const double wmean = std::accumulate(w.begin(), w.end(), 0.0) / n;
  for (double& x : w) x /= wmean;
  Eigen::Vector3d centroid = Eigen::Vector3d::Zero();
  for (int i = 0; i < n; ++i) centroid += w[i] * g[i];
  centroid /= n;
  Eigen::Matrix3d cov = Eigen::Matrix3d::Zero();
  for (int i = 0; i < n; ++i) cov += w[i] * (g[i] - centroid) * (g[i] - centroid).transpose();
  Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> es(cov);
  const Eigen::Matrix3d basis = es.eigenvectors();  // columns by ascending variance
  const double size = std::sqrt(std::max(es.eigenvalues()(2), 0.0) / n);
  if (!(size > 0)) return std::nullopt;

  // (1) h(t) from each initial parameterisation; keep the better.
  const int nc = std::clamp(n / m, 3, std::max(3, options.blend_max_control_points));
  std::vector<Eigen::Vector3d> h;
  std::vector<double> t;
  double best = INFINITY;
  for (int init = 0; init < 2; ++init) {
    std::vector<double> ti = init == 0 ? line_parameters(g, w, centroid, basis)
                                       : angle_parameters(g, centroid, basis);
    std::vector<Eigen::Vector3d> hi;
    double e = INFINITY;
    // Fit, correct the parameters, fit again (the paper's step 2 correction,
    // used once more to settle the curve).
    for (int round = 0; round < 2; ++round) {
      if (!fit_curve(g, w, ti, nc, options.blend_end_weight, hi)) break;
      e = curve_residual(g, w, ti, hi);
    }
    if (e < best) best = e, h = hi, t = ti;
  }
  if (!std::isfinite(best)) return std::nullopt;

  // (2) Circles in windows of m barycentres sorted by t (stride m/2).
  std::vector<int> order(n);
  std::iota(order.begin(), order.end(), 0);
  std::stable_sort(order.begin(), order.end(), [&](int a, int b) { return t[a] < t[b]; });
  std::vector<Eigen::Vector3d> centers;
  std::vector<double> radii, center_t, center_w;
  std::vector<Eigen::Vector2d> q(m);
  std::vector<double> qw(m);
  for (int start = 0; start + m <= n; start += std::max(1, m / 2)) {
    const double tm = 0.5 * (t[order[start]] + t[order[start + m - 1]]);
    const Eigen::Vector3d o = detail::curve_point(h, tm);
    Eigen::Vector3d normal = detail::curve_derivative(h, tm);
    if (!(normal.norm() > 0)) continue;
    normal.normalize();
    const Eigen::Vector3d e1 = normal.unitOrthogonal(), e2 = normal.cross(e1);
    for (int k = 0; k < m; ++k) {
      const Eigen::Vector3d x = g[order[start + k]] - o;
      q[k] = Eigen::Vector2d(x.dot(e1), x.dot(e2));
      qw[k] = w[order[start + k]];
    }
    const auto circle = detail::pratt_fit<2>(std::span<const Eigen::Vector2d>(q),
                                             std::span<const double>(qw), options.max_radius_ratio);
    if (!circle) continue;
    centers.push_back(o + circle->center.x() * e1 + circle->center.y() * e2);
    radii.push_back(circle->radius);
    center_t.push_back(tm);
    center_w.push_back(1.0);
  }
  if (centers.size() < 2) return std::nullopt;

  // (3) Consistent radii, then the centre trajectory.
  const double rmean = std::accumulate(radii.begin(), radii.end(), 0.0) / radii.size();
  double var = 0;
  for (double r : radii) var += (r - rmean) * (r - rmean);
  const double deviation = std::sqrt(var / radii.size()) / rmean;
  if (!(deviation <= options.blend_max_radius_deviation)) return std::nullopt;
  if (!(rmean <= options.max_radius_ratio * size)) return std::nullopt;
  const double t0 = center_t.front(), t1 = center_t.back();
  if (!(t1 > t0)) return std::nullopt;
  for (double& x : center_t) x = (x - t0) / (t1 - t0);
  const int ncc = std::clamp(static_cast<int>(centers.size()) / 2, 3,
                             std::max(3, options.blend_max_control_points));
  Blend blend;
  if (!fit_curve(centers, center_w, center_t, ncc, options.blend_end_weight, blend.control))
    return std::nullopt;
  blend.radius = rmean;
  for (const auto& c : blend.control)
    if (!c.allFinite()) return std::nullopt;
  // The control polygon's end legs define the rays: they must not vanish.
  if (!((blend.control[1] - blend.control[0]).norm() > 0) ||
      !((blend.control.back() - blend.control[blend.control.size() - 2]).norm() > 0))
    return std::nullopt;
  return blend;
}

}  // namespace hvsa
