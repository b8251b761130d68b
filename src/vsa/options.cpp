// The one check of Options; errors name the option's field.
#include <cmath>
#include <string>

#include "hvsa/approximate.h"
#include "hvsa/errors.h"

namespace hvsa {
namespace {

void require(bool ok, const std::string& what) {
  if (!ok) throw UsageError(what);
}

void validate(const Convergence& c, const std::string& phase) {
  require(c.max_iterations >= 1, phase + ".max_iterations must be at least 1 (got " +
                                     std::to_string(c.max_iterations) + ")");
  require(c.tolerance >= 0.0 && std::isfinite(c.tolerance), phase + ".tolerance must be a finite number >= 0");
  require(c.patience >= 0, phase + ".patience must be >= 0");
  require(c.teleport_iterations >= 1, phase + ".teleport_iterations must be at least 1");
}

}  // namespace

void validate(const Options& o) {
  require(o.proxies >= 1, "k must be at least 1 (got " + std::to_string(o.proxies) + ")");
  validate(o.planar, "planar");
  validate(o.hybrid, "hybrid");
  require(o.relaxations >= 0, "relaxations must be >= 0");
  require(!o.max_teleports || *o.max_teleports >= 0, "max_teleports must be >= 0");
  require(o.teleport_batch >= 0, "teleport_batch must be >= 0");
  require(o.curvature_rings >= 1, "curvature_rings must be at least 1");
  validate(o.multiresolution.fine, "multiresolution.fine");
  require(o.multiresolution.coarse_faces >= 1000, "multiresolution.coarse_faces must be at least 1000");
  require(o.fit.max_radius_ratio > 0 && std::isfinite(o.fit.max_radius_ratio),
          "fit.max_radius_ratio must be a finite number > 0");
  require(o.type_margin >= 0 && std::isfinite(o.type_margin), "type_margin must be a finite number >= 0");
  require(o.fit.max_axis_spread >= 0 && o.fit.max_axis_spread <= 1, "fit.max_axis_spread must be in [0, 1]");
}

}  // namespace hvsa
