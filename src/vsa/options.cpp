#include <cmath>
#include <string>

#include "hvsa/approximate.h"
#include "hvsa/errors.h"

namespace hvsa {

void validate(const Options& o) {
  if (o.proxies < 1) throw UsageError("k must be at least 1 (got " + std::to_string(o.proxies) + ")");
  if (o.max_iterations < 1)
    throw UsageError("max-iters must be at least 1 (got " + std::to_string(o.max_iterations) + ")");
  if (!(o.tolerance >= 0.0) || !std::isfinite(o.tolerance) || !(o.hybrid_tolerance >= 0.0) ||
      !std::isfinite(o.hybrid_tolerance))
    throw UsageError("tol must be a finite number >= 0");
  if (o.relaxations < 0) throw UsageError("relaxations must be >= 0");
  if (o.teleport_iterations < 1 || o.hybrid_teleport_iterations < 1)
    throw UsageError("teleport iterations must be >= 1");
  if (o.patience < 0 || o.hybrid_patience < 0) throw UsageError("patience must be >= 0");
  if (o.teleport_batch < 0) throw UsageError("teleport batch must be >= 0");
  if (o.curvature_rings < 1) throw UsageError("curvature rings must be >= 1");
  if (!(o.fit.max_radius_ratio > 0) || !std::isfinite(o.fit.max_radius_ratio))
    throw UsageError("max radius ratio must be a finite number > 0");
  if (!(o.fit.max_axis_spread >= 0) || !(o.fit.max_axis_spread <= 1))
    throw UsageError("max axis spread must be in [0, 1]");
}

}  // namespace hvsa
