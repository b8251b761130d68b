// The geometric refinement steps of fit_sphere, fit_cylinder and fit_blend,
// callable on a fit made without refinement: fit_region compares the types
// unrefined and then refines the winner from that very fit, instead of
// fitting it again from scratch. fit_X(options with refine) ==
// refine_X(fit_X(options without refine)).
#pragma once
#include <optional>
#include <span>

#include "hvsa/fit.h"

namespace hvsa::detail {

/// Levenberg–Marquardt on eq. (1) from `start`; never worse than `start`.
Sphere refine_sphere(const FaceData& d, std::span<const int> face_ids, const Sphere& start);

/// Levenberg–Marquardt on eq. (1) from `start`; `start` is kept when the
/// refined radius exceeds options.max_radius_ratio × the region's RMS size.
Cylinder refine_cylinder(const FaceData& d, std::span<const int> face_ids, const Cylinder& start,
                         const FitOptions& options);

/// Levenberg–Marquardt on the corners (at most options.blend_refine_iterations
/// steps; exact blends are recovered to rounding);
/// `start` is kept when the refined path is not admissible; empty when the
/// refinement diverged.
std::optional<Blend> refine_blend(const FaceData& d, std::span<const int> face_ids, const Blend& start,
                                  const FitOptions& options);

}  // namespace hvsa::detail
