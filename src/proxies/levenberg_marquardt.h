// A small Levenberg–Marquardt loop for the geometric refinement of fits
// (a handful of parameters, many residuals). The problem hands over the cost
// Σ r² and, when asked, the normal equations JᵀJ and Jᵀr from its analytic
// Jacobian, accumulated without storing J; they are solved with Eigen's LDLT.
#pragma once
#include <Eigen/Cholesky>
#include <Eigen/Core>
#include <cmath>

namespace hvsa::detail {

/// `problem(x, JtJ, Jtr)` returns Σ r² at the parameters x and, when JtJ and
/// Jtr are not null, sets them to JᵀJ and Jᵀr there. Returns the refined x;
/// never worse than the start (in Σ r²).
template <int N, class Problem>
Eigen::Matrix<double, N, 1> levenberg_marquardt(Problem&& problem, Eigen::Matrix<double, N, 1> x,
                                                int max_iterations = 30) {
  using Vec = Eigen::Matrix<double, N, 1>;
  using Mat = Eigen::Matrix<double, N, N>;
  Mat JtJ;
  Vec g;
  double cost = problem(x, &JtJ, &g);
  if (!std::isfinite(cost)) return x;
  double mu = 1e-3;
  for (int it = 0; it < max_iterations; ++it) {
    if (it > 0) problem(x, &JtJ, &g);
    if (!(g.squaredNorm() > 0)) break;  // at a stationary point (scale-free test)
    bool improved = false;
    for (int tries = 0; tries < 10 && !improved; ++tries) {
      Mat A = JtJ;
      A.diagonal() += mu * (JtJ.diagonal().array() + 1e-12).matrix();
      const Vec step = A.ldlt().solve(-g);
      if (!step.allFinite()) break;
      const Vec x_try = x + step;
      const double c = problem(x_try, nullptr, nullptr);
      if (std::isfinite(c) && c < cost) {
        const bool tiny = cost - c <= 1e-14 * cost;
        x = x_try, cost = c, mu = std::max(mu / 3, 1e-12), improved = true;
        if (tiny) return x;
      } else {
        mu *= 4;
      }
    }
    if (!improved) break;
  }
  return x;
}

}  // namespace hvsa::detail
