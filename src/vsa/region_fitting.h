// Fitting (paper §3, "New Elements Embedding"): each region gets the
// allowed proxy type of least energy.
#pragma once
#include <span>

#include "proxies/plane.h"
#include "vsa/vsa_state.h"

namespace hvsa::detail {

/// Refits every proxy to its region: the allowed type of least energy.
void fit_proxies(VsaState& s);

/// Whether the proxy's normal N must be flipped for the region: most of its
/// area's face normals disagree with N (the inside of a hole). Under L2,1
/// the flip is part of the error; under L2 it only orients the output.
bool majority_flip(const VsaState& s, std::span<const int> faces, const Proxy& shape);

struct RegionFit {
  RegionProxy proxy;
  double energy;
};

/// Best allowed proxy for a set of faces and its energy under the metric;
/// `refine` = false gives a quick estimate for merge costs: no
/// Levenberg–Marquardt refinement and no blend. `previous`: the region's
/// proxy fitted to nearly the same faces, a start for the refinement.
RegionFit fit_region(const VsaState& s, std::span<const int> faces, const PlaneMoments& moments,
                     bool refine, const RegionProxy* previous = nullptr);

/// The region's proxy refined to its faces, of the same type (planes: the
/// closed-form fit of the moments).
RegionFit refit_keeping_type(const VsaState& s, std::span<const int> faces, const PlaneMoments& moments,
                             const RegionProxy& previous);

/// The region's final proxy refined by distance to its faces (its type
/// kept), where that lowers its L2 energy (eq. 1, the squared distance
/// integrated over the faces), with its energy under the metric: L2,1
/// compares face normals with the proxy's at the barycentres, which lie
/// inside a curved surface (the chords), so its optimum is a sphere
/// slightly too small and off centre (0.6 % of the radius on an exact cap),
/// and it does not see a cylinder's radius at all; the distance fit of exact
/// data is exact, and what the vertex projection and the errors measure.
/// Planes stay as they are (the metric's own fit). Then, where the simplest
/// allowed type that grows from the proxy's is costly (the blend from a
/// cylinder, where no torus may be), it is grown once and replaces the
/// proxy when it beats it by Occam's margin under the metric, lowers the L2
/// energy, and still wins without the tenth of the area the proxy fits worst
/// (the proxy refitted to the rest).
RegionFit polish_region(const VsaState& s, std::span<const int> faces, const RegionProxy& proxy);

}  // namespace hvsa::detail
