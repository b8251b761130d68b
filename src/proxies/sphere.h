// Sphere proxies (paper §3.1): the fit, and its refinement (callable on a
// fit made without it: see ProxyTypeTraits::refine in proxies/proxy_types.h).
#pragma once
#include <optional>
#include <span>

#include "hvsa/approximate.h"
#include "hvsa/proxy.h"
#include "mesh/face_data.h"

namespace hvsa {

/// Pratt's sphere through the area-weighted barycentres (paper §3.1), then
/// (options.refine) Levenberg–Marquardt on Σ|T| (|g − c| − r)². Empty when
/// fewer than 4 faces have area, the barycentres coincide, or the radius
/// exceeds options.max_radius_ratio × the region's RMS size (a flat region).
std::optional<Sphere> fit_sphere(const FaceData& faces, std::span<const int> face_ids,
                                 const FitOptions& options = {});

namespace detail {

/// Levenberg–Marquardt on eq. (1) from `start`; never worse than `start`.
Sphere refine_sphere(const FaceData& d, std::span<const int> face_ids, const Sphere& start);

}  // namespace detail

}  // namespace hvsa
