#include "proxies/cone.h"

#include <Eigen/Eigenvalues>
#include <cmath>

#include "proxies/l2_residuals.h"
#include "proxies/axis_tilt.h"
#include "proxies/levenberg_marquardt.h"
#include "proxies/region_samples.h"

namespace hvsa {
namespace {

// A cone has 6 degrees of freedom, and a fit of about as many faces is exact
// on anything (a nearly flat cone of 6 faces on fandisk at k = 200, its apex
// inside them): three faces per parameter.
constexpr std::size_t kMinFaces = 3 * 6;

bool admissible(const Cone& c, const Eigen::Vector3d& centroid, double size, const FitOptions& o) {
  return c.apex.allFinite() && c.axis.allFinite() && std::isfinite(c.half_angle) &&
         c.half_angle >= kMinConeHalfAngle && c.half_angle <= kMaxConeHalfAngle &&
         (c.apex - centroid).norm() <= o.max_radius_ratio * size;
}

// Least eigenvector of the centred, area-weighted normal covariance; empty
// when the normals barely spread (a plane).
std::optional<Eigen::Vector3d> axis_from_normals(const detail::RegionSamples& s) {
  Eigen::Vector3d mean = Eigen::Vector3d::Zero();
  for (std::size_t i = 0; i < s.size(); ++i) mean += s.weight[i] * s.normal[i];
  mean /= s.total_weight;
  Eigen::Matrix3d C = Eigen::Matrix3d::Zero();
  for (std::size_t i = 0; i < s.size(); ++i) {
    const Eigen::Vector3d n = s.normal[i] - mean;
    C += s.weight[i] * n * n.transpose();
  }
  C /= s.total_weight;
  // Normals within ~0.5° of each other: no axis to speak of.
  if (!(C.trace() > 1e-4)) return std::nullopt;
  Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> es(C);
  return es.eigenvectors().col(0).normalized();
}

// The point nearest (least squares) to every face plane.
std::optional<Eigen::Vector3d> apex_from_planes(const detail::RegionSamples& s) {
  Eigen::Matrix3d N = Eigen::Matrix3d::Zero();
  Eigen::Vector3d b = Eigen::Vector3d::Zero();
  for (std::size_t i = 0; i < s.size(); ++i) {
    N += s.weight[i] * s.normal[i] * s.normal[i].transpose();
    b += s.weight[i] * s.normal[i] * s.normal[i].dot(s.point[i]);
  }
  const Eigen::Vector3d x = N.ldlt().solve(b);
  if (!x.allFinite()) return std::nullopt;
  return x;
}

}  // namespace

std::optional<Cone> fit_cone(const FaceData& d, std::span<const int> face_ids, const FitOptions& options) {
  const detail::RegionSamples s(d, face_ids);
  if (s.size() < kMinFaces) return std::nullopt;
  const double size = detail::rms_size(s.point, s.weight);
  if (!(size > 0)) return std::nullopt;
  const auto axis = axis_from_normals(s);
  if (!axis) return std::nullopt;
  // A cone's normals make the angle 90° − θ with its axis: (n·a)² = sin²θ.
  double along2 = 0;
  for (std::size_t i = 0; i < s.size(); ++i) along2 += s.weight[i] * std::pow(s.normal[i].dot(*axis), 2);
  along2 /= s.total_weight;
  if (along2 < 0.5 * std::pow(std::sin(kMinConeHalfAngle), 2)) return std::nullopt;  // a cylinder
  const auto apex = apex_from_planes(s);
  if (!apex) return std::nullopt;
  // The generator: the principal direction of the barycentres in (h, ρ).
  Eigen::Matrix2d M = Eigen::Matrix2d::Zero();
  double h_sum = 0;
  for (std::size_t i = 0; i < s.size(); ++i) {
    const Eigen::Vector3d v = s.point[i] - *apex;
    const double h = axis->dot(v);
    const double rho = (v - *axis * h).norm();
    const Eigen::Vector2d q(h, rho);
    M += s.weight[i] * q * q.transpose();
    h_sum += s.weight[i] * h;
  }
  Cone cone;
  cone.apex = *apex;
  cone.axis = h_sum >= 0 ? *axis : Eigen::Vector3d(-*axis);
  // Fold the barycentres onto the nappe they are in (h ≥ 0).
  Eigen::Vector2d dir;
  {
    Eigen::Matrix2d F = M;
    if (h_sum < 0) F(0, 1) = F(1, 0) = -M(0, 1);
    Eigen::SelfAdjointEigenSolver<Eigen::Matrix2d> es(F);
    dir = es.eigenvectors().col(1);
    if (dir.x() < 0) dir = -dir;
  }
  cone.half_angle = std::atan2(std::abs(dir.y()), dir.x());
  if (!admissible(cone, s.centroid(), size, options)) return std::nullopt;
  if (options.refine) cone = detail::refine_cone(d, face_ids, cone, options);
  return cone;
}

namespace detail {

Cone refine_cone(const FaceData& d, std::span<const int> face_ids, const Cone& start,
                 const FitOptions& options) {
  const RegionSamples s(d, face_ids);
  if (s.size() == 0) return start;
  const double size = rms_size(s.point, s.weight);
  const AxisTilt tilt(start.axis);
  const Eigen::Vector3d apex0 = start.apex;
  // x = (axis tilt along u, v; apex shift in units of size; half-angle change).
  using Vec = Eigen::Matrix<double, 6, 1>;
  auto unpack = [&](const Vec& x) {
    return Cone{apex0 + size * x.segment<3>(2), tilt.axis(x(0), x(1)),
                start.half_angle + x(5)};
  };
  const L2Residuals l2(d, face_ids);
  auto problem = [&](const Vec& x, Eigen::Matrix<double, 6, 6>* JtJ, Vec* Jtr) {
    double blen;
    const Eigen::Vector3d a = tilt.axis(x(0), x(1), blen), apex = apex0 + size * x.segment<3>(2);
    const double theta = start.half_angle + x(5), cs = std::cos(theta), sn = std::sin(theta);
    return l2.evaluate<6>(
        [&](const Eigen::Vector3d& p, Eigen::Matrix<double, 1, 6>* grad) {
          const AxialPoint q(a, apex, p);
          const Eigen::Vector3d& v = q.offset;
          const double h = q.h, rho = q.rho;
          const double along = h * cs + rho * sn;  // position along the generator
          if (along < 0) {  // nearest the apex
            const double len = v.norm();
            if (grad) {
              grad->setZero();
              if (len > 0) grad->segment<3>(2) = (-size / len) * v.transpose();
            }
            return len;
          }
          if (grad) {
            // d = ρ cos θ − h sin θ: ∂d/∂apex = −n, ∂d/∂θ = −along, and
            // ∂d/∂a·(I − aaᵀ)e = −along (r̂·e) for a tilt e of the axis.
            const Eigen::Vector3d r = rho > 0 ? Eigen::Vector3d(q.w / rho) : Eigen::Vector3d::Zero();
            const Eigen::Vector3d n = r * cs - a * sn;
            *grad << -along * r.dot(tilt.u) / blen, -along * r.dot(tilt.v) / blen, -size * n.transpose(), -along;
          }
          return rho * cs - h * sn;
        },
        JtJ, Jtr);
  };
  const Cone refined = unpack(levenberg_marquardt<6>(problem, Vec::Zero()));
  return admissible(refined, s.centroid(), size, options) ? refined : start;
}

}  // namespace detail
}  // namespace hvsa
