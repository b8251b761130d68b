// The table of proxy types: one entry per alternative of hvsa::Proxy, with
// everything the partition and the outputs need to know of it. The partition
// (src/vsa) is generic over this table and names no type; a new type is a new
// file under src/proxies plus one entry here, and the static_asserts in
// proxy_types.cpp flag an entry that is missing or out of order.
#pragma once
#include <array>
#include <cstdint>
#include <optional>
#include <span>
#include <string_view>

#include "hvsa/approximate.h"
#include "hvsa/proxy.h"
#include "mesh/face_data.h"

namespace hvsa::detail {

/// What a fit reads besides the faces.
struct FitInput {
  const FaceData& faces;
  /// Per vertex of faces.positions: the least-curvature direction (zero where
  /// unknown); empty until a type with `needs_curvature` is allowed.
  std::span<const Eigen::Vector3d> least_curvature;
};

struct ProxyTypeTraits {
  ProxyType type;
  std::string_view name;               ///< in --primitives, proxies.json, reports
  std::string_view plural;             ///< in phase names ("spheres+cylinders", "cones+tori")
  int phase;                           ///< progressive partitioning phase that brings it in
  std::array<std::uint8_t, 3> colour;  ///< --color-by type
  /// Its fit reads FitInput::least_curvature.
  bool needs_curvature = false;
  /// Its fit is expensive (blends): tried only when refining and on regions
  /// whose normals bend; not tried again for a few fits after it lost; and,
  /// when it lost unrefined by less than a factor, refined and compared
  /// refined against refined.
  bool costly = false;
  /// Its final proxy is refined by distance once the partition is final
  /// (detail::polish_region). Not blends: on fandisk at k = 24 the pipe
  /// surface of the blends so refined was up to 2.4e-4 of the diagonal from
  /// the blend's own distance (Step.FandiskApproximation; 2e-11 unrefined).
  bool polished = true;
  /// The proxy by distance once the partition is final, from `start` (of
  /// this type), when that is not `refine` (null: `refine`). The plane's:
  /// under L2,1 the engine's plane has the faces' mean normal, which does not
  /// see where the faces lie (rocker-arm k = 30: the L2 planes were
  /// 1.7-12.6 times closer to their faces in L2 energy for its four worst
  /// planes).
  std::optional<Proxy> (*polish)(const FitInput& in, std::span<const int> faces, const Proxy& start,
                                 const FitOptions& options) = nullptr;
  /// Bit t set: every proxy of type t is a limit of this type (a plane is a
  /// sphere of infinite radius, a cylinder a cone of angle 0 or a blend on a
  /// straight path, ...). Against such a simpler type this one must win by
  /// Options::type_margin (Occam's razor); against the others, by any amount.
  std::uint32_t generalises = 0;
  /// Fit without refinement to the faces; empty when the type does not
  /// apply. Null for the plane, whose closed-form fit comes from the
  /// region's moments.
  std::optional<Proxy> (*fit)(const FitInput& in, std::span<const int> faces,
                              const FitOptions& options) = nullptr;
  /// Fewer refinement steps for a start already refined to nearly the same
  /// faces (the region's previous proxy, or a runner-up); null: no change.
  void (*warm_start)(FitOptions& options) = nullptr;
  /// Refinement from `start` (of this type); empty when it fails. Null when
  /// the fit is exact (the plane). It is callable on a fit made without it:
  /// fit_region compares the types unrefined and refines the winner from
  /// that very fit instead of fitting it again, so for every type
  /// fit_X(options with refine) == refine_X(fit_X(options without refine)).
  std::optional<Proxy> (*refine)(const FitInput& in, std::span<const int> faces, const Proxy& start,
                                 const FitOptions& options) = nullptr;
  /// Bit t set: `grow` refines this type from a refined proxy of type t,
  /// seen as this type's limit (a cylinder as a torus of infinite R).
  std::uint32_t grows_from = 0;
  /// The refinement of this type from `simpler` (of a type in grows_from);
  /// empty when it stays the simpler type. fit_region tries it on a region
  /// whose refined winner is of such a type: the unrefined fits are compared
  /// first, and where this type's own unrefined fit is poor (a narrow band
  /// of a big torus blurs its normal lines) it would never be refined. A
  /// costly type is not grown there: polish_region grows it once the
  /// partition is final, and only where it is the simplest allowed type that
  /// grows from the proxy's (the blend from a cylinder where no torus may be).
  std::optional<Proxy> (*grow)(const FitInput& in, std::span<const int> faces, const Proxy& simpler,
                               const FitOptions& options) = nullptr;
};

constexpr int kProxyTypes = static_cast<int>(std::variant_size_v<Proxy>);

/// Every type, in the order of the variant (the simplest first: a later type
/// must fit strictly better to be chosen).
const std::array<ProxyTypeTraits, kProxyTypes>& proxy_types();
inline const ProxyTypeTraits& traits(ProxyType type) { return proxy_types()[static_cast<int>(type)]; }
constexpr std::uint32_t type_bit(ProxyType t) { return 1u << static_cast<unsigned>(t); }

}  // namespace hvsa::detail
