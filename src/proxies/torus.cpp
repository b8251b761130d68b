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

// A torus has 7 degrees of freedom, and a fit of about as many faces is
// exact on anything (a sliver of a dozen faces between two patches):
// three faces per parameter.
constexpr int kMinFaces = 3 * 7;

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

// A torus seen from its faces: a point p on the tube's centre circle near
// them, the axis direction b, the unit n from p towards the centre (⟂ b),
// the curvature κ = 1/R of the centre circle (the centre at p + n/κ; κ = 0: a
// cylinder about the line through p along b × n) and the minor radius r.
struct Band {
  Vector3d p, b, n;
  double kappa, r;
};

// The band of `t` nearest the points' weighted mean.
Band band_of(const Torus& t, const Vector3d& mean) {
  Vector3d radial = mean - t.center;
  radial -= radial.dot(t.axis) * t.axis;
  if (!(radial.norm() > 0)) radial = t.axis.unitOrthogonal();
  const Vector3d n = -radial.normalized();
  return {t.center - t.major_radius * n, t.axis, n, 1.0 / t.major_radius, t.minor_radius};
}

// A cylinder as the band of curvature 0 bending towards the points' mean.
Band band_of(const Cylinder& c, const Vector3d& mean) {
  Vector3d y = mean - c.point;
  const Vector3d foot = c.point + y.dot(c.axis) * c.axis;
  Vector3d radial = mean - foot;
  if (!(radial.norm() > 0)) radial = c.axis.unitOrthogonal();
  const Vector3d n = radial.normalized();
  return {foot, c.axis.cross(n).normalized(), n, 0.0, c.radius};
}

Vector3d weighted_mean(const detail::L2Residuals& l2) {
  Vector3d mean = Vector3d::Zero();
  double wsum = 0;
  for (std::size_t i = 0; i < l2.points.size(); ++i)
    mean += l2.vertex_weight[i] * l2.points[i], wsum += l2.vertex_weight[i];
  return wsum > 0 ? Vector3d(mean / wsum) : Vector3d::Zero();
}

// Levenberg–Marquardt on eq. (1) from a starting band; returns the refined
// band, empty when no step is taken. About the band rather than the
// centre and R: moving p moves the band, tilting b turns the torus about p,
// and κ bends it. About the centre (far away on a narrow fillet of a big
// torus) a tilt swings the band by R times the angle, R, the centre and the
// tilt are nearly dependent, and the steps crawl along the valley: on
// fandisk's top face (R = 2.6, r = 0.19, a twentieth of the turn), 30 steps
// about the centre lowered the energy 1.6 times, about the band 14,000 times.
std::optional<Band> refine_band(const Band& start, const detail::L2Residuals& l2) {
  // The start's frame: b0 (the axis), n0 (towards the centre), t0 = n0 × b0
  // (the tube's tangent at p0).
  const Vector3d b0 = start.b, n0 = start.n, t0 = n0.cross(b0), p0 = start.p;
  const double r0 = start.r, kappa0 = start.kappa, L = r0;
  using Vec = Eigen::Matrix<double, 7, 1>;
  struct Frame {
    Vector3d b, n, p, ref;
    double blen, mlen, kappa, r;
  };
  // x = (axis tilt along t0, n0; turn of n about the axis; shift of p along
  // n0, b0 in units of L; κ change in units of 1/L; log r/r0). p does not
  // slide along the tube: that would move the torus along t, which on a
  // narrow band is nearly its turn about its own axis (a symmetry), and the
  // steps would crawl along that valley.
  auto frame = [&](const Vec& x) {
    Frame f;
    const Vector3d bb = b0 + x(0) * t0 + x(1) * n0;
    f.blen = bb.norm();
    f.b = bb / f.blen;
    f.ref = n0 + x(2) * t0;
    const Vector3d m = f.ref - f.ref.dot(f.b) * f.b;
    f.mlen = m.norm();
    f.n = m / f.mlen;
    f.p = p0 + L * (x(3) * n0 + x(4) * b0);
    f.kappa = kappa0 + x(5) / L;
    f.r = r0 * std::exp(x(6));
    return f;
  };
  auto problem = [&](const Vec& x, Eigen::Matrix<double, 7, 7>* JtJ, Vec* Jtr) {
    const Frame f = frame(x);
    if (!(f.mlen > 1e-6)) return std::numeric_limits<double>::infinity();
    const double k = f.kappa;
    // Derivatives of b and n by the three frame parameters.
    Vector3d db[3], dn[3];
    auto dn_of = [&](const Vector3d& dm) { return Vector3d((dm - f.n.dot(dm) * f.n) / f.mlen); };
    for (int j = 0; j < 2; ++j) {
      const Vector3d dir = j == 0 ? t0 : n0;
      db[j] = (dir - f.b.dot(dir) * f.b) / f.blen;
      dn[j] = dn_of(-f.ref.dot(db[j]) * f.b - f.ref.dot(f.b) * db[j]);
    }
    db[2] = Vector3d::Zero();
    dn[2] = dn_of(t0 - t0.dot(f.b) * f.b);
    return l2.evaluate<7>(
        [&](const Vector3d& y, Eigen::Matrix<double, 1, 7>* grad) {
          const Vector3d e = y - f.p;
          const double beta = e.dot(f.b), nu = e.dot(f.n);
          const double q2 = std::max(e.squaredNorm() - beta * beta, 0.0);
          // ρ − R = (κq² − 2ν) / (1 + κρ), κρ = sqrt(κ²q² − 2κν + 1): no
          // cancellation as κ → 0 (a cylinder about the line through p along b × n).
          const double D2 = std::max(k * k * q2 - 2 * k * nu + 1, 0.0), D = std::sqrt(D2);
          const double N = k * q2 - 2 * nu, den = 1 + D;
          const double fm = N / den, Q = std::hypot(fm, beta);
          if (grad) {
            if (Q > 0 && D > 0) {
              const double den2 = den * den;
              const double df_dk = (q2 * den - N * (k * q2 - nu) / D) / den2;
              const double df_dq2 = (k * den - N * k * k / (2 * D)) / den2;
              const double df_dnu = (-2 * den + N * k / D) / den2;
              const double dd_df = fm / Q, dd_dbeta = beta / Q;
              // q² = |e|² − β²: ∂q² = 2e·∂e − 2β∂β.
              auto total = [&](const Vector3d& de, double dbeta, double dnu) {
                const double dq2 = 2 * e.dot(de) - 2 * beta * dbeta;
                return dd_df * (df_dq2 * dq2 + df_dnu * dnu) + dd_dbeta * dbeta;
              };
              Eigen::Matrix<double, 1, 7>& g = *grad;
              for (int j = 0; j < 3; ++j) g(j) = total(Vector3d::Zero(), e.dot(db[j]), e.dot(dn[j]));
              const Vector3d shifts[2] = {n0, b0};
              for (int j = 0; j < 2; ++j) {
                const Vector3d de = -L * shifts[j];
                g(3 + j) = total(de, de.dot(f.b), de.dot(f.n));
              }
              g(5) = dd_df * df_dk / L;
              g(6) = -f.r;
            } else {
              grad->setZero();
              (*grad)(6) = -f.r;
            }
          }
          return Q - f.r;
        },
        JtJ, Jtr);
  };
  const Vec x = detail::levenberg_marquardt<7>(problem, Vec::Zero());
  if (x.isZero(0)) return std::nullopt;
  const Frame f = frame(x);
  return Band{f.p, f.b, f.n, f.kappa, f.r};
}

// The torus of a band; empty when it is (numerically) a cylinder.
std::optional<Torus> torus_of(const Band& band) {
  if (!(std::abs(band.kappa) > 0)) return std::nullopt;
  const Torus t{band.p + band.n / band.kappa, band.b, 1.0 / std::abs(band.kappa), band.r};
  if (!is_valid(t)) return std::nullopt;
  return t;
}

// Two starts: the torus itself, and its band straightened (a cylinder along
// the tube's tangent at p, bending towards the faces). From a torus fitted to
// the normal lines of a narrow band the steps can crawl along the valley the
// band leaves (a twentieth of the turn of R/r = 13.7: R still 7e-4 of the
// diagonal off after 30 steps, 8e-5 after 300), where from the straightened
// band they reach the exact torus; elsewhere the first start is usually the
// better. The lower energy of those with R and r within `bound` wins.
Torus refine_torus(const Torus& t, const detail::L2Residuals& l2, double bound) {
  const Vector3d mean = weighted_mean(l2);
  const Band start = band_of(t, mean);
  std::optional<Torus> best;
  double best_cost = std::numeric_limits<double>::infinity();
  auto cost = [&](const Torus& x) {
    return l2.evaluate<1>([&](const Vector3d& p, Eigen::Matrix<double, 1, 1>*) { return signed_distance(x, p); },
                          nullptr, nullptr);
  };
  const Band straightened = band_of(Cylinder{start.p, start.n.cross(start.b), start.r}, mean);
  for (const Band& from : {start, straightened})
    if (const auto refined = refine_band(from, l2))
      if (const auto candidate = torus_of(*refined);
          candidate && candidate->major_radius <= bound && candidate->minor_radius <= bound) {
        const double c = cost(*candidate);
        if (c < best_cost) best_cost = c, best = candidate;
      }
  // No step taken from either: the very start, bit for bit.
  return best && best_cost <= cost(t) ? *best : t;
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
  return hvsa::refine_torus(start, l2, bound);
}

std::optional<Torus> torus_from_cylinder(const FaceData& d, std::span<const int> face_ids, const Cylinder& start,
                                         const FitOptions& options) {
  const Samples s(d, face_ids);
  if (s.size() < static_cast<std::size_t>(kMinFaces)) return std::nullopt;
  Vector3d centroid;
  const double bound = options.max_radius_ratio * region_size(s, centroid);
  const L2Residuals l2(d, face_ids);
  const auto refined = refine_band(band_of(start, weighted_mean(l2)), l2);
  if (!refined) return std::nullopt;
  const auto t = torus_of(*refined);
  // A ring torus (R > r): a cylinder bent about an axis outside it.
  if (!t || t->major_radius > bound || t->minor_radius > bound || !(t->major_radius > t->minor_radius))
    return std::nullopt;
  return t;
}

}  // namespace detail
}  // namespace hvsa
