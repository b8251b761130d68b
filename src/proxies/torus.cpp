#include "proxies/torus.h"

#include <Eigen/Eigenvalues>
#include <array>
#include <cmath>
#include <limits>
#include <vector>

#include "proxies/l2_residuals.h"
#include "proxies/levenberg_marquardt.h"
#include "proxies/metric.h"
#include "proxies/pratt.h"
#include "proxies/region_samples.h"

namespace hvsa {
namespace {

using Eigen::Vector3d;

// A torus has 7 degrees of freedom.
constexpr int kMinFaces = 7;

using Samples = detail::RegionSamples;

// Area-weighted centroid and RMS distance of the barycentres to it: the
// frame of the line fit and the scale of the radius bound.
double region_size(const Samples& s, Vector3d& centroid) {
  if (!(s.total_weight > 0)) return 0;
  centroid = s.centroid();
  return detail::rms_size(s.point, s.weight);
}

struct Line {
  Vector3d point, direction;
};

// Lines meeting the normal lines best (see torus.h), one per eigenvector of
// the Schur complement, in `out`; returns how many (0 when degenerate).
// Coordinates centred on `centroid` and scaled by `size`, so that moments
// and directions weigh alike for any position and size.
int axis_candidates(const Samples& s, const Vector3d& centroid, double size, std::array<Line, 3>& out) {
  using Mat6 = Eigen::Matrix<double, 6, 6>;
  using Vec6 = Eigen::Matrix<double, 6, 1>;
  Mat6 M = Mat6::Zero();
  double wsum = 0;
  for (std::size_t i = 0; i < s.size(); ++i) {
    const Vector3d x = (s.point[i] - centroid) / size;
    Vec6 z;
    z << x.cross(s.normal[i]), s.normal[i];  // Plücker coordinates (moment, direction) of the normal line
    M.noalias() += s.weight[i] * z * z.transpose();
    wsum += s.weight[i];
  }
  M /= wsum;
  // Residual a·m + n·b, minimised over b for each a: b = −Ann⁺ Anm a.
  // Ann = Σ w nnᵀ is singular for a cylinder (normals ⟂ axis): pseudo-inverse.
  const Eigen::Matrix3d Amm = M.topLeftCorner<3, 3>(), Amn = M.topRightCorner<3, 3>();
  Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> en(M.bottomRightCorner<3, 3>());
  if (en.info() != Eigen::Success) return 0;
  const double lmax = en.eigenvalues()(2);
  Eigen::Vector3d inv = Eigen::Vector3d::Zero();
  for (int k = 0; k < 3; ++k)
    if (en.eigenvalues()(k) > 1e-10 * lmax) inv(k) = 1.0 / en.eigenvalues()(k);
  const Eigen::Matrix3d Ann_pinv = en.eigenvectors() * inv.asDiagonal() * en.eigenvectors().transpose();
  const Eigen::Matrix3d B = -Ann_pinv * Amn.transpose();  // b = B a
  const Eigen::Matrix3d S = Amm + Amn * B;                 // Schur complement
  Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> es(0.5 * (S + S.transpose()));
  if (es.info() != Eigen::Success || !es.eigenvalues().allFinite()) return 0;
  int count = 0;
  for (int k = 0; k < 3; ++k) {
    const Vector3d a = es.eigenvectors().col(k).normalized();
    Vector3d b = B * a;
    b -= a.dot(b) * a;  // a true line (Plücker relation a·b = 0)
    const Vector3d foot = a.cross(b);  // the axis point nearest the centroid
    const Line line{centroid + size * foot, a};
    if (line.point.allFinite() && line.direction.allFinite()) out[count++] = line;
  }
  return count;
}

// The torus whose meridian circle is Pratt's circle of the barycentres in
// the half-plane (ρ, h) about `axis`; `q` is work space.
std::optional<Torus> torus_about_axis(const Samples& s, const Line& axis, double bound,
                                      std::vector<Eigen::Vector2d>& q) {
  q.resize(s.size());
  for (std::size_t i = 0; i < s.size(); ++i) {
    const Vector3d y = s.point[i] - axis.point;
    const double h = axis.direction.dot(y);
    q[i] = Eigen::Vector2d((y - h * axis.direction).norm(), h);
  }
  // Pratt's own bound is relative to the spread of (ρ, h), smaller than the
  // region for a narrow band: it only rejects A = 0 here, the 3D bound follows.
  const auto circle = detail::pratt_fit<2>(std::span<const Eigen::Vector2d>(q), std::span<const double>(s.weight),
                                           std::numeric_limits<double>::max());
  if (!circle) return std::nullopt;
  const double R = circle->center.x(), r = circle->radius;
  if (!(R > 0) || R > bound || r > bound) return std::nullopt;
  const Torus t{axis.point + circle->center.y() * axis.direction, axis.direction, R, r};
  if (!is_valid(t)) return std::nullopt;
  return t;
}

// Levenberg–Marquardt on eq. (1) from a starting torus.
Torus refine_torus(const Torus& t, const detail::L2Residuals& l2) {
  const Vector3d a0 = t.axis, u = a0.unitOrthogonal(), v = a0.cross(u), c0 = t.center;
  const double R0 = t.major_radius, r0 = t.minor_radius, L = R0 + r0;
  using Vec = Eigen::Matrix<double, 7, 1>;
  // x = (axis tilt along u, v; centre shift along u, v, a0 in units of L; log R/R0; log r/r0).
  auto unpack = [&](const Vec& x) {
    return Torus{c0 + L * (x(2) * u + x(3) * v + x(4) * a0), (a0 + x(0) * u + x(1) * v).normalized(),
                 R0 * std::exp(x(5)), r0 * std::exp(x(6))};
  };
  auto problem = [&](const Vec& x, Eigen::Matrix<double, 7, 7>* JtJ, Vec* Jtr) {
    const Vector3d b = a0 + x(0) * u + x(1) * v;
    const double blen = b.norm();
    const Vector3d a = b / blen, c = c0 + L * (x(2) * u + x(3) * v + x(4) * a0);
    const double R = R0 * std::exp(x(5)), r = r0 * std::exp(x(6));
    const double au = a.dot(u), av = a.dot(v), aa0 = a.dot(a0);
    return l2.evaluate<7>(
        [&](const Vector3d& p, Eigen::Matrix<double, 1, 7>* grad) {
          const Vector3d y = p - c;
          const double h = a.dot(y);
          const Vector3d w = y - h * a;
          const double rho = w.norm(), dr = rho - R, q = std::hypot(dr, h);
          if (grad) {
            if (q > 0) {
              // d = q − r, q = |(ρ − R, h)|: ∂d/∂ρ = (ρ−R)/q, ∂d/∂h = h/q.
              // Tilt: ∂a/∂x₀ = (I − aaᵀ)u/|b|, ∂h/∂a = y, ∂ρ/∂a = −h ŵ (ŵ ⟂ a).
              // Shift: ∂h/∂c = −a, ∂ρ/∂c = −ŵ.
              const double dq_rho = dr / q, dq_h = h / q;
              const Vector3d wh = rho > 0 ? Vector3d(w / rho) : Vector3d::Zero();
              const double wu = wh.dot(u), wv = wh.dot(v);
              *grad << (dq_h * w.dot(u) - dq_rho * h * wu) / blen,
                  (dq_h * w.dot(v) - dq_rho * h * wv) / blen, -L * (dq_rho * wu + dq_h * au),
                  -L * (dq_rho * wv + dq_h * av), -L * (dq_rho * wh.dot(a0) + dq_h * aa0), -dq_rho * R, -r;
            } else {
              *grad << 0, 0, 0, 0, 0, 0, -r;
            }
          }
          return q - r;
        },
        JtJ, Jtr);
  };
  const Vec x = detail::levenberg_marquardt<7>(problem, Vec::Zero());
  if (x.isZero(0)) return t;  // no step taken: the very start, bit for bit
  const Torus refined = unpack(x);
  return is_valid(refined) ? refined : t;
}

}  // namespace

std::optional<Torus> fit_torus(const FaceData& d, std::span<const int> face_ids, const FitOptions& options) {
  const Samples s(d, face_ids);
  if (s.size() < static_cast<std::size_t>(kMinFaces)) return std::nullopt;
  Vector3d centroid;
  const double size = region_size(s, centroid);
  if (!(size > 0) || !std::isfinite(size)) return std::nullopt;

  // (Nearly) parallel normals: a plane, whose normal lines meet no line in particular.
  Eigen::Matrix3d normal_cov = Eigen::Matrix3d::Zero();
  for (std::size_t i = 0; i < s.size(); ++i) normal_cov += s.weight[i] * s.normal[i] * s.normal[i].transpose();
  Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> en(normal_cov);
  if (!(en.eigenvalues()(1) > 1e-8 * normal_cov.trace())) return std::nullopt;

  std::array<Line, 3> axes;
  const int count = axis_candidates(s, centroid, size, axes);
  const double bound = options.max_radius_ratio * size;
  // Candidates compared before refinement; only the best is refined.
  std::optional<Torus> best;
  double best_energy = std::numeric_limits<double>::infinity();
  std::vector<Eigen::Vector2d> q;
  for (int k = 0; k < count; ++k) {
    const auto t = torus_about_axis(s, axes[k], bound, q);
    if (!t) continue;
    const double e = l2_energy(d, face_ids, *t);
    if (e < best_energy) best_energy = e, best = t;
  }
  if (best && options.refine) best = detail::refine_torus(d, face_ids, *best, options);
  return best;
}

namespace detail {

std::optional<Torus> refine_torus(const FaceData& d, std::span<const int> face_ids, const Torus& start,
                                  const FitOptions& options) {
  if (!is_valid(start)) return std::nullopt;
  const Samples s(d, face_ids);
  if ((s.size() == 0)) return std::nullopt;
  Vector3d centroid;
  const double bound = options.max_radius_ratio * region_size(s, centroid);
  const L2Residuals l2(d, face_ids);
  const Torus refined = hvsa::refine_torus(start, l2);
  if (refined.major_radius > bound || refined.minor_radius > bound) return start;
  return refined;
}

}  // namespace detail
}  // namespace hvsa
