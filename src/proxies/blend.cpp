#include <Eigen/Cholesky>
#include <Eigen/Eigenvalues>
#include <algorithm>
#include <cmath>
#include <numeric>
#include <vector>

#include "proxies/bspline.h"
#include "proxies/pratt.h"
#include "proxies/blend.h"
#include "proxies/levenberg_marquardt.h"
#include "proxies/metric.h"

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
                                     const Eigen::Vector3d& centroid, const Eigen::Matrix3d& basis,
                                     double& largest_gap) {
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
  largest_gap = gap;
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
  const detail::ExtendedCurve curve(control);
  for (std::size_t i = 0; i < g.size(); ++i) {
    const auto c = curve.closest(g[i]);
    t[i] = std::clamp(c.t, 0.0, 1.0);
    e += w[i] * c.distance * c.distance;
  }
  return e;
}

bool admissible_path(const Blend& b);

// Levenberg–Marquardt (detail::levenberg_marquardt, of dynamic size) on the
// geometric distance of the corners, Σ w (|x − c(t*)| − r)², over all control
// points and the radius. The foot points t* are re-solved (globally, on the
// curve and its rays) at every trial and reused for the next Jacobian; the
// distance's derivative along the curve vanishes there, so the Jacobian
// −N(t*)·uᵀ (u the unit direction from the foot to the corner) is exact, also
// on the rays, where the foot P0 + s(P0 − P1) depends on the two end control
// points with weights 1 + s and −s.
//
// Nothing here may bias an exactly representable blend: a parabola (or a
// line) is one quadratic polynomial, a clamped uniform quadratic B-spline for
// any number of segments, and its tube is then fitted to rounding. Hence no
// penalty on second differences and none of the paper's end linearity
// ω(P0 − 2P1 + P2) = 0 (both held a parabola's path 2 % of r off). What the
// distances leave undetermined — the parameterisation along the path (smooth
// reparameterisations are nearly in the spline space) and the part of the
// path beyond the data — is fixed by weak fairness rows (10⁻² Σw/#control)
// that vanish on every single quadratic: third differences of the inner
// control points P1 … Pn−1 (they are q(k + ½) − q″/8) and the end points as
// q's extrapolation, P0 = 2P1 − 1.5P2 + 0.5P3 (likewise at the other end).
// Without them the ill-conditioned modes wander and the refinement stalls far
// from the optimum.
//
// The damping is in the metric M = (Σw/#control)(DᵀD + 10⁻³ I) on the control
// points (D: second differences) and 10⁻³ Σw on the radius, so that a damped
// step is smooth along the path; it acts on the step only and does not move
// the optimum. A trial that loses the radius' sign or makes the path
// inadmissible costs +∞ (refused; the start itself need not be admissible). Stops after `iterations` accepted steps or
// 2·`iterations` trials, when the step is below 10⁻¹⁰ of the size (the
// path's length plus r), when the cost falls by less than 10⁻⁶ of itself
// (converged on inexact data: what remains is far below the noise's effect on
// the parameters) or below 10⁻²⁴ Σw size² (an exact fit: RMS residual below
// 10⁻¹² of the size).
void refine_corners(Blend& b, const std::vector<Eigen::Vector3d>& x, const std::vector<double>& w,
                    int iterations) {
  const int nc = static_cast<int>(b.control.size()), n = 3 * nc + 1, segments = nc - 2;
  double wsum = 0;
  for (double v : w) wsum += v;
  // Fairness rows Σ c_a P_{j+a}, zero for every path that is a single
  // quadratic polynomial q (a parabola, a line): the inner control points are
  // P_{k+1} = q(k + ½) − q″/8, so their third differences vanish, and the end
  // points are q's extrapolation, P0 = 2P1 − 1.5P2 + 0.5P3 (likewise at the
  // other end).
  struct FairRow {
    int j;
    double c[4];
  };
  std::vector<FairRow> fairness;
  for (int j = 1; j + 4 < nc; ++j) fairness.push_back({j, {1, -3, 3, -1}});
  if (nc >= 5) {
    fairness.push_back({0, {1, -2, 1.5, -0.5}});
    fairness.push_back({nc - 4, {-0.5, 1.5, -2, 1}});
  }
  const double fair = 1e-2 * wsum / nc;
  Blend trial = b;
  auto unpack = [&](const Eigen::VectorXd& p) {
    for (int k = 0; k < nc; ++k) trial.control[k] = p.segment<3>(3 * k);
    trial.radius = p(n - 1);
  };
  // The foot points of the parameters evaluated last (see levenberg_marquardt).
  std::vector<detail::ClosestOnCurve> feet(x.size());
  Eigen::VectorXd evaluated;
  double evaluated_cost = INFINITY;
  auto cost_of = [&](const Eigen::VectorXd& p) {
    unpack(p);
    // The start is refined even when it is not admissible; a trial must be.
    const bool is_trial = evaluated.size() != 0;
    evaluated = p;
    if (is_trial && (!(trial.radius > 0) || !admissible_path(trial))) return evaluated_cost = INFINITY;
    double e = 0;
    const detail::ExtendedCurve curve(trial.control);
    for (std::size_t i = 0; i < x.size(); ++i) {
      feet[i] = curve.closest(x[i]);
      const double d = feet[i].distance - trial.radius;
      e += w[i] * d * d;
    }
    for (const auto& row : fairness) {
      Eigen::Vector3d value = Eigen::Vector3d::Zero();
      for (int a = 0; a < 4; ++a) value += row.c[a] * trial.control[row.j + a];
      e += fair * value.squaredNorm();
    }
    return evaluated_cost = e;
  };
  auto problem = [&](const Eigen::VectorXd& p, Eigen::MatrixXd* JtJ, Eigen::VectorXd* Jtr) {
    if (!JtJ) return cost_of(p);
    if (evaluated.size() != p.size() || evaluated != p) cost_of(p);
    JtJ->setZero(), Jtr->setZero();
    for (std::size_t i = 0; i < x.size(); ++i) {
      const auto& foot = feet[i];
      if (!(foot.distance > 0)) continue;
      const Eigen::Vector3d u = (x[i] - foot.point) / foot.distance;
      // c(t*) as a combination of control points.
      int idx[3];
      double wt[3];
      int count = 0;
      if (foot.t < 0) {
        const double s = -foot.t * 2 * segments;
        idx[0] = 0, wt[0] = 1 + s, idx[1] = 1, wt[1] = -s, count = 2;
      } else if (foot.t > 1) {
        const double s = (foot.t - 1) * 2 * segments;
        idx[0] = nc - 1, wt[0] = 1 + s, idx[1] = nc - 2, wt[1] = -s, count = 2;
      } else {
        const int j = detail::quadratic_basis(nc, foot.t, wt);
        idx[0] = j, idx[1] = j + 1, idx[2] = j + 2, count = 3;
      }
      // r_i = |x − c| − r;  ∂r_i/∂P_k = −wt_k uᵀ,  ∂r_i/∂r = −1. The row has
      // at most 3·3 + 1 non-zeros: accumulate only those.
      int col[10];
      double val[10];
      int nz = 0;
      for (int a = 0; a < count; ++a)
        for (int c = 0; c < 3; ++c) col[nz] = 3 * idx[a] + c, val[nz++] = -wt[a] * u(c);
      col[nz] = n - 1, val[nz++] = -1;
      const double r = foot.distance - p(n - 1);
      for (int a = 0; a < nz; ++a) {
        (*Jtr)(col[a]) += w[i] * r * val[a];
        for (int c = 0; c < nz; ++c) (*JtJ)(col[a], col[c]) += w[i] * val[a] * val[c];
      }
    }
    for (const auto& row : fairness) {
      Eigen::Vector3d value = Eigen::Vector3d::Zero();
      for (int a = 0; a < 4; ++a) value += row.c[a] * p.segment<3>(3 * (row.j + a));
      for (int k = 0; k < 3; ++k)
        for (int a = 0; a < 4; ++a) {
          (*Jtr)(3 * (row.j + a) + k) += fair * row.c[a] * value(k);
          for (int e = 0; e < 4; ++e)
            (*JtJ)(3 * (row.j + a) + k, 3 * (row.j + e) + k) += fair * row.c[a] * row.c[e];
        }
    }
    return evaluated_cost;
  };
  Eigen::VectorXd start(n);
  for (int k = 0; k < nc; ++k) start.segment<3>(3 * k) = b.control[k];
  start(n - 1) = b.radius;
  double extent = 0;
  for (int k = 1; k < nc; ++k) extent += (b.control[k] - b.control[k - 1]).norm();
  const double size = extent + b.radius;
  // The damping metric (constant: it depends on the indices only).
  Eigen::MatrixXd M = Eigen::MatrixXd::Zero(n, n);
  {
    const double per_control = wsum / nc;
    for (int j = 0; j + 3 <= nc; ++j) {
      const double c[3] = {1, -2, 1};
      for (int a = 0; a < 3; ++a)
        for (int e = 0; e < 3; ++e)
          for (int k = 0; k < 3; ++k) M(3 * (j + a) + k, 3 * (j + e) + k) += per_control * c[a] * c[e];
    }
    for (int k = 0; k < 3 * nc; ++k) M(k, k) += 1e-3 * per_control;
    M(n - 1, n - 1) = 1e-3 * wsum;
  }
  detail::LmSettings settings;
  settings.max_steps = iterations;
  settings.max_trials = 2 * iterations;
  settings.min_relative_gain = 1e-6;
  settings.min_step = 1e-10 * size;
  settings.min_cost = 1e-24 * wsum * size * size;
  settings.min_damping = 1e-15;
  unpack(detail::levenberg_marquardt<Eigen::Dynamic>(problem, start, settings, &M));
  b = trial;
}

// A rolling ball needs a centre path that neither turns back on itself at an
// end (a folded end leg puts the end ray inside the tube and turns the blend
// into a capsule that swallows neighbouring caps) nor bends tighter than the
// ball (curvature < 1/r, else the envelope self-intersects).
bool admissible_path(const Blend& b) {
  const auto& P = b.control;
  Eigen::Vector3d previous = Eigen::Vector3d::Zero();
  for (int s = 0; s <= 64; ++s) {
    const double t = s / 64.0, h = 1e-4;
    const Eigen::Vector3d d1 = detail::curve_derivative(P, t);
    const Eigen::Vector3d d2 =
        (detail::curve_derivative(P, std::min(1.0, t + h)) - detail::curve_derivative(P, std::max(0.0, t - h))) /
        (std::min(1.0, t + h) - std::max(0.0, t - h));
    const double speed = d1.norm();
    if (!(speed > 0)) return false;
    if (s > 0 && d1.dot(previous) <= 0) return false;  // the path turns back
    previous = d1;
    if (d1.cross(d2).norm() / (speed * speed * speed) * b.radius >= 1.0) return false;
  }
  return true;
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
  // A ring (points all around their centroid, two comparable principal
  // spreads) is parameterised by angle; anything else by its line. Residuals
  // cannot choose: a folded curve through a strip can fit it closely.
  double gap = 2 * M_PI;
  const std::vector<double> by_angle = angle_parameters(g, centroid, basis, gap);
  const bool ring = gap < 0.5 * M_PI && es.eigenvalues()(1) > 0.25 * es.eigenvalues()(2);
  if (ring) {
    // An open path around a ring leaves a gap where its ends do not meet: the
    // barycentres within 20° of the cut are repeated past the other end, so
    // that the two ends overlap and the tube closes. Their angle is already a
    // parameter along the ring; the closest-point correction would fold the
    // copies back onto one branch, so it is not applied.
    const double span = 2 * M_PI - gap, overlap = (M_PI / 9) / span;
    const std::size_t n0 = g.size();
    std::vector<double> tr = by_angle;
    for (std::size_t i = 0; i < n0; ++i) {
      if (by_angle[i] < overlap) g.push_back(g[i]), w.push_back(w[i]), tr.push_back(by_angle[i] + 1);
      if (by_angle[i] > 1 - overlap) g.push_back(g[i]), w.push_back(w[i]), tr.push_back(by_angle[i] - 1);
    }
    for (double& x : tr) x = (x + overlap) / (1 + 2 * overlap);
    if (fit_curve(g, w, tr, nc, options.blend_end_weight, h)) best = 0, t = tr;
  } else {
    std::vector<double> ti = line_parameters(g, w, centroid, basis);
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
  const int count = static_cast<int>(g.size());  // rings repeat some barycentres
  std::vector<int> order(count);
  std::iota(order.begin(), order.end(), 0);
  std::stable_sort(order.begin(), order.end(), [&](int a, int b) { return t[a] < t[b]; });
  std::vector<Eigen::Vector3d> centers;
  std::vector<double> radii, center_t, center_w;
  std::vector<Eigen::Vector2d> q(m);
  std::vector<double> qw(m);
  for (int start = 0; start + m <= count; start += std::max(1, m / 2)) {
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

  // (3) Consistent radii, then the centre trajectory. Windows at the ends mix
  // barycentres whose parameters were clamped to 0 or 1 and give wrong
  // circles: windows off the median radius by more than 25 % are dropped
  // first, and at least half of them must remain.
  std::vector<double> sorted_r = radii;
  std::nth_element(sorted_r.begin(), sorted_r.begin() + sorted_r.size() / 2, sorted_r.end());
  const double median = sorted_r[sorted_r.size() / 2];
  {
    std::size_t kept = 0;
    for (std::size_t i = 0; i < radii.size(); ++i)
      if (std::abs(radii[i] - median) <= 0.25 * median) {
        radii[kept] = radii[i], centers[kept] = centers[i], center_t[kept] = center_t[i];
        ++kept;
      }
    if (kept < 2 || 2 * kept < radii.size()) return std::nullopt;
    radii.resize(kept), centers.resize(kept), center_t.resize(kept), center_w.resize(kept);
  }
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
  if (!admissible_path(blend)) return std::nullopt;
  if (options.refine) return detail::refine_blend(d, face_ids, blend, options);
  return blend;
}

namespace detail {

std::optional<Blend> refine_blend(const FaceData& d, std::span<const int> face_ids, const Blend& start,
                                  const FitOptions& options) {
  // Each corner once, weighted by a third of the area of its faces in the
  // region: the sum over every face's three corners, with a sixth of the
  // closest-point searches on a closed mesh (each vertex has about six faces).
  std::vector<std::pair<int, double>> weighted;
  weighted.reserve(3 * face_ids.size());
  for (int f : face_ids)
    if (d.area[f] > 0)
      for (int v : d.triangles[f]) weighted.push_back({v, d.area[f] / 3});
  std::sort(weighted.begin(), weighted.end());
  std::vector<Eigen::Vector3d> corners;
  std::vector<double> cw;
  for (std::size_t i = 0; i < weighted.size();) {
    const int v = weighted[i].first;
    double w = 0;
    for (; i < weighted.size() && weighted[i].first == v; ++i) w += weighted[i].second;
    corners.push_back(d.positions[v]);
    cw.push_back(w);
  }
  Blend blend = start;
  refine_corners(blend, corners, cw, options.blend_refine_iterations);
  for (const auto& c : blend.control)
    if (!c.allFinite()) return std::nullopt;
  if (!admissible_path(blend)) return start;
  return blend;
}

std::optional<Blend> blend_from_cylinder(const FaceData& d, std::span<const int> face_ids, const Cylinder& start,
                                         const FitOptions& options) {
  const double length = start.axis.norm();
  if (!(length > 0) || !std::isfinite(length) || !start.point.allFinite() || !std::isfinite(start.radius))
    return std::nullopt;
  const Eigen::Vector3d axis = start.axis / length;
  double lo = INFINITY, hi = -INFINITY;
  int n = 0;
  for (int f : face_ids)
    if (d.area[f] > 0) {
      const double s = (d.barycenter[f] - start.point).dot(axis);
      lo = std::min(lo, s), hi = std::max(hi, s);
      ++n;
    }
  // As many faces as fit_blend needs (two windows): fewer do not determine a
  // bending path.
  if (n < 2 * std::max(options.blend_window, 6) || !(hi > lo) || !(start.radius > 0)) return std::nullopt;
  Blend straight;
  straight.radius = start.radius;
  for (int j = 0; j < 3; ++j) straight.control.push_back(start.point + axis * (lo + 0.5 * j * (hi - lo)));
  return refine_blend(d, face_ids, straight, options);
}

}  // namespace detail
}  // namespace hvsa
