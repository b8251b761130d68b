#include "proxies/pratt.h"

#include <Eigen/Eigenvalues>
#include <cmath>
#include <limits>

namespace hvsa::detail {

template <int D>
std::optional<PrattFit<D>> pratt_fit(std::span<const Eigen::Matrix<double, D, 1>> points,
                                     std::span<const double> weights, double max_radius_ratio) {
  using Vec = Eigen::Matrix<double, D, 1>;
  constexpr int N = D + 2;
  using Mat = Eigen::Matrix<double, N, N>;
  double wsum = 0;
  int weighted = 0;
  Vec c0 = Vec::Zero();
  for (std::size_t i = 0; i < points.size(); ++i) {
    if (!(weights[i] > 0)) continue;
    wsum += weights[i];
    c0 += weights[i] * points[i];
    ++weighted;
  }
  if (weighted < D + 1 || !(wsum > 0)) return std::nullopt;
  c0 /= wsum;
  double spread = 0;
  for (std::size_t i = 0; i < points.size(); ++i)
    if (weights[i] > 0) spread += weights[i] * (points[i] - c0).squaredNorm();
  const double scale = std::sqrt(spread / wsum);
  if (!(scale > 0) || !std::isfinite(scale)) return std::nullopt;

  Mat M = Mat::Zero();
  for (std::size_t i = 0; i < points.size(); ++i) {
    if (!(weights[i] > 0)) continue;
    const Vec x = (points[i] - c0) / scale;
    Eigen::Matrix<double, N, 1> z;
    z(0) = x.squaredNorm();
    z.template segment<D>(1) = x;
    z(N - 1) = 1.0;
    M.noalias() += (weights[i] / wsum) * z * z.transpose();
  }
  // Constraint matrix Q (aᵀQa = |b|² − 4AE) and its inverse.
  Mat Qinv = Mat::Zero();
  Qinv.template block<D, D>(1, 1).setIdentity();
  Qinv(0, N - 1) = Qinv(N - 1, 0) = -0.5;
  Mat Q = Mat::Zero();
  Q.template block<D, D>(1, 1).setIdentity();
  Q(0, N - 1) = Q(N - 1, 0) = -2.0;

  // M a = η Q a  <=>  Q⁻¹ M a = η a; the fit is the admissible eigenvector
  // (aᵀQa > 0) of smallest η = aᵀMa.
  Eigen::EigenSolver<Mat> es(Qinv * M);
  if (es.info() != Eigen::Success) return std::nullopt;
  double best = std::numeric_limits<double>::infinity();
  Eigen::Matrix<double, N, 1> a_best;
  for (int j = 0; j < N; ++j) {
    const auto lambda = es.eigenvalues()(j);
    if (std::abs(lambda.imag()) > 1e-9 * (1 + std::abs(lambda.real()))) continue;
    Eigen::Matrix<double, N, 1> a = es.eigenvectors().col(j).real();
    const double q = a.dot(Q * a);
    if (!(q > 1e-14 * a.squaredNorm())) continue;
    a /= std::sqrt(q);
    const double eta = a.dot(M * a);
    if (eta < best) best = eta, a_best = a;
  }
  if (!std::isfinite(best)) return std::nullopt;
  const double A = a_best(0);
  // r = sqrt(|b|² − 4AE) / (2|A|) = 1 / (2|A|) in the scaled frame.
  if (!(std::abs(A) * 2.0 * max_radius_ratio > 1.0)) return std::nullopt;
  PrattFit<D> fit;
  fit.center = c0 + scale * (-a_best.template segment<D>(1) / (2.0 * A));
  fit.radius = scale / (2.0 * std::abs(A));
  if (!fit.center.allFinite() || !std::isfinite(fit.radius) || !(fit.radius > 0)) return std::nullopt;
  return fit;
}

template std::optional<PrattFit<2>> pratt_fit<2>(std::span<const Eigen::Vector2d>, std::span<const double>,
                                                 double);
template std::optional<PrattFit<3>> pratt_fit<3>(std::span<const Eigen::Vector3d>, std::span<const double>,
                                                 double);

}  // namespace hvsa::detail
