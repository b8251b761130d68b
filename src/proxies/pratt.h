// Pratt's algebraic fit of a sphere (D = 3) or circle (D = 2) to weighted
// points (Pratt 1987; paper §3.1): minimise Σ w f(x)², f(x) = A|x|² + b·x + E,
// subject to |b|² − 4AE = 1, a (D+2)×(D+2) generalised eigenproblem.
//
// The points are first centred on their weighted centroid and scaled by their
// RMS distance to it, so that the moment matrix is well conditioned for small
// patches far from the origin. A (near-)flat point set gives A → 0, an
// unbounded radius: the fit is rejected when the radius exceeds
// `max_radius_ratio` times the RMS size of the points (also when the points
// coincide, or fewer than D+1 carry weight).
#pragma once
#include <Eigen/Core>
#include <optional>
#include <span>

namespace hvsa::detail {

template <int D>
struct PrattFit {
  Eigen::Matrix<double, D, 1> center;
  double radius;
};

/// Defined in pratt.cpp for D = 2 and 3 only: Eigen's general eigensolver
/// is slow to compile, and instantiating it once saves a minute per build.
template <int D>
std::optional<PrattFit<D>> pratt_fit(std::span<const Eigen::Matrix<double, D, 1>> points,
                                     std::span<const double> weights, double max_radius_ratio);

extern template std::optional<PrattFit<2>> pratt_fit<2>(std::span<const Eigen::Vector2d>,
                                                        std::span<const double>, double);
extern template std::optional<PrattFit<3>> pratt_fit<3>(std::span<const Eigen::Vector3d>,
                                                        std::span<const double>, double);

}  // namespace hvsa::detail
