// A small Levenberg–Marquardt loop for the geometric refinement of fits
// (a handful of parameters, many residuals). Jacobians by forward
// differences; the normal equations are solved with Eigen's LDLT.
#pragma once
#include <Eigen/Cholesky>
#include <Eigen/Core>
#include <cmath>

namespace hvsa::detail {

/// `residuals(x, r)` fills r (size m) for parameters x (size n). Returns the
/// refined x; never worse than the start (in Σ r²).
template <class Residuals>
Eigen::VectorXd levenberg_marquardt(Residuals&& residuals, Eigen::VectorXd x, int m,
                                    int max_iterations = 30) {
  const int n = static_cast<int>(x.size());
  Eigen::VectorXd r(m), r_try(m), r_h(m);
  residuals(x, r);
  double cost = r.squaredNorm();
  if (!std::isfinite(cost)) return x;
  double mu = 1e-3;
  Eigen::MatrixXd J(m, n);
  for (int it = 0; it < max_iterations; ++it) {
    for (int j = 0; j < n; ++j) {
      const double h = 1e-7 * (1.0 + std::abs(x(j)));
      Eigen::VectorXd xh = x;
      xh(j) += h;
      residuals(xh, r_h);
      J.col(j) = (r_h - r) / h;
    }
    const Eigen::MatrixXd JtJ = J.transpose() * J;
    const Eigen::VectorXd g = J.transpose() * r;
    if (!(g.squaredNorm() > 0)) break;  // at a stationary point (scale-free test)
    bool improved = false;
    for (int tries = 0; tries < 10 && !improved; ++tries) {
      Eigen::MatrixXd A = JtJ;
      A.diagonal() += mu * (JtJ.diagonal().array() + 1e-12).matrix();
      const Eigen::VectorXd step = A.ldlt().solve(-g);
      if (!step.allFinite()) break;
      const Eigen::VectorXd x_try = x + step;
      residuals(x_try, r_try);
      const double c = r_try.squaredNorm();
      if (std::isfinite(c) && c < cost) {
        const bool tiny = cost - c <= 1e-14 * cost;
        x = x_try, r = r_try, cost = c, mu = std::max(mu / 3, 1e-12), improved = true;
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
