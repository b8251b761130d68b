// The one Levenberg–Marquardt loop of the geometric refinements (spheres,
// cylinders, cones, tori: a handful of parameters; blends: a dynamic number
// of control points). The problem hands over the cost Σ r² and, when asked,
// the normal equations JᵀJ and Jᵀr from its analytic Jacobian, accumulated
// without storing J; each damped step is solved with Eigen's LDLT.
#pragma once
#include <Eigen/Cholesky>
#include <Eigen/Core>
#include <algorithm>
#include <climits>
#include <cmath>
#include <limits>

namespace hvsa::detail {

/// When the loop stops. Defaults suit the small fits; the blend's are in
/// proxies/blend.cpp.
struct LmSettings {
  int max_steps = 30;               ///< accepted steps
  int max_trials = INT_MAX;         ///< trials, accepted or refused
  double min_relative_gain = 1e-14;  ///< stop after a step that lowers the cost by at most this fraction
  double min_step = 0;              ///< stop after a step of at most this max-norm
  double min_cost = 0;              ///< stop once the cost is at most this (an exact fit)
  double min_damping = 1e-12;       ///< μ never falls below this
};

/// `problem(x, JtJ, Jtr)` returns Σ r² at the parameters x (+∞ where x is
/// inadmissible) and, when JtJ and Jtr are not null, sets them to JᵀJ and
/// Jᵀr there. The normal equations are only ever asked for at the x of the
/// cost evaluated last (the start, or the trial just accepted), so a problem
/// may reuse what that evaluation found (closest points).
///
/// The damping is μ·diag(JᵀJ) (Marquardt's scaling, + 10⁻¹² of its largest
/// entry so that a parameter the data do not see stays bounded) or, when `metric` is given,
/// μ·metric. μ starts at 10⁻³, is divided by 3 after an accepted step and
/// multiplied by 4 after a refused one (a higher cost, +∞, or a step that is
/// not finite); 10 refusals in a row stop the loop, as does a vanishing
/// gradient. Returns the refined x; never worse than the start (in Σ r²).
template <int N, class Problem>
Eigen::Matrix<double, N, 1> levenberg_marquardt(Problem&& problem, Eigen::Matrix<double, N, 1> x,
                                                const LmSettings& settings = {},
                                                const Eigen::Matrix<double, N, N>* metric = nullptr) {
  using Vec = Eigen::Matrix<double, N, 1>;
  using Mat = Eigen::Matrix<double, N, N>;
  if (settings.max_steps <= 0) return x;
  const Eigen::Index n = x.size();
  Mat JtJ(n, n);
  Vec g(n);
  double cost = problem(x, &JtJ, &g);
  if (!std::isfinite(cost)) return x;
  double mu = 1e-3;
  int steps = 0, trials = 0, refused = 0;
  bool assemble = false;
  while (steps < settings.max_steps && trials++ < settings.max_trials && refused < 10) {
    if (assemble) problem(x, &JtJ, &g), assemble = false;
    if (!(g.squaredNorm() > 0)) break;  // at a stationary point (scale-free test)
    Mat A = JtJ;
    // The floor under Marquardt's scaling, relative to the largest curvature
    // of the cost: the same steps at any scale of the data (an absolute
    // 1e-12 outweighed JᵀJ below 2⁻¹⁸ of a unit part and stalled the fits).
    const double floor = std::max(JtJ.diagonal().cwiseAbs().maxCoeff(), std::numeric_limits<double>::min());
    if (metric)
      A += mu * *metric;
    else
      A.diagonal() += mu * (JtJ.diagonal().array() + 1e-12 * floor).matrix();
    const Vec step = A.ldlt().solve(-g);
    if (!step.allFinite()) {
      mu *= 4, ++refused;
      continue;
    }
    const Vec x_try = x + step;
    const double c = problem(x_try, nullptr, nullptr);
    if (!(std::isfinite(c) && c < cost)) {
      mu *= 4, ++refused;
      continue;
    }
    const bool small_step = step.template lpNorm<Eigen::Infinity>() <= settings.min_step;
    const bool small_gain = cost - c <= settings.min_relative_gain * cost;
    x = x_try, cost = c, mu = std::max(mu / 3, settings.min_damping);
    refused = 0, ++steps, assemble = true;
    if (small_step || small_gain || cost <= settings.min_cost) break;
  }
  return x;
}

}  // namespace hvsa::detail
