// Shape proxies (paper §3, "New Surface Elements"). A proxy answers two
// questions, the signed distance of a point and the unit normal at a point
// (paper §3, "Modified Metrics"). A new type is added to the variant, with its
// entry in the table of types (src/proxies/proxy_types.cpp, whose
// static_asserts flag a missing entry); the compiler lists every std::visit
// that must learn it, and the partitioning never changes.
#pragma once
#include <Eigen/Core>
#include <Eigen/Geometry>
#include <array>
#include <cstdint>
#include <optional>
#include <span>
#include <string_view>
#include <variant>
#include <vector>

namespace hvsa {

/// The plane {x : normal·(x − point) = 0}; `normal` has unit length.
struct Plane {
  Eigen::Vector3d point = Eigen::Vector3d::Zero();
  Eigen::Vector3d normal = Eigen::Vector3d::UnitZ();
};

/// The sphere |x − center| = radius, radius > 0.
struct Sphere {
  Eigen::Vector3d center = Eigen::Vector3d::Zero();
  double radius = 1.0;
};

/// The infinite cylinder of points at `radius` > 0 from the axis line through
/// `point` with unit direction `axis`.
struct Cylinder {
  Eigen::Vector3d point = Eigen::Vector3d::Zero();
  Eigen::Vector3d axis = Eigen::Vector3d::UnitZ();
  double radius = 1.0;
};

/// One nappe of a right circular cone: the points x with x − apex at
/// `half_angle` (radians, in [kMinConeHalfAngle, kMaxConeHalfAngle]) from the
/// unit `axis`, which points from the apex into the nappe. Signed distance of
/// x (exact): in the half-plane through the axis and x, with h = axis·(x −
/// apex) and ρ the distance of x to the axis line, the distance to the ray
/// t(cos θ, sin θ), t ≥ 0, positive when ρ cos θ > h sin θ (outside the solid
/// cone, which includes every point behind the apex). A point beyond the
/// apex is measured to the apex, the nearest point of the nappe.
struct Cone {
  Eigen::Vector3d apex = Eigen::Vector3d::Zero();
  Eigen::Vector3d axis = Eigen::Vector3d::UnitZ();
  double half_angle = 0.7853981633974483;  // 45°
};

/// A cone nearer a cylinder (0) or a plane (π/2) than these bounds is not a
/// cone: its fit is rejected and the simpler type takes the region.
inline constexpr double kMinConeHalfAngle = 0.017453292519943295;  // 1°
inline constexpr double kMaxConeHalfAngle = 1.5533430342749532;    // 89°

/// Torus: the points at `minor_radius` > 0 from the circle of
/// `major_radius` ≥ 0 about the unit `axis` through `center`, in the plane
/// ⟂ axis through `center`. Signed distance of x (exact):
/// sqrt((ρ − R)² + h²) − r with h = axis·(x − center) and ρ the distance of x
/// to the axis line, positive outside the tube. R < r (a spindle torus) is
/// allowed: the formula is still the distance to the tube's surface.
struct Torus {
  Eigen::Vector3d center = Eigen::Vector3d::Zero();
  Eigen::Vector3d axis = Eigen::Vector3d::UnitZ();
  double major_radius = 2.0;
  double minor_radius = 1.0;
};

/// Rolling-ball blend (paper §3.3): the envelope of a ball of `radius` > 0
/// whose centre runs along c(t), a uniform quadratic B-spline clamped at both
/// ends (knots 0,0,0,1,2,…,m,m,m over m = #control − 2 segments, mapped to
/// t ∈ [0,1]), extended beyond both ends by rays along its end tangents
/// (c(0) + s(P0 − P1), c(1) + s(Pn − Pn−1), s ≥ 0). Distance of x:
/// d(x, c) − radius, with d(x, c) the distance to the curve or the rays.
struct Blend {
  std::vector<Eigen::Vector3d> control;  ///< >= 3 control points of c(t)
  double radius = 1.0;
};

using Proxy = std::variant<Plane, Sphere, Cylinder, Cone, Torus, Blend>;

enum class ProxyType { Plane = 0, Sphere = 1, Cylinder = 2, Cone = 3, Torus = 4, Blend = 5 };

inline ProxyType type_of(const Proxy& proxy) { return static_cast<ProxyType>(proxy.index()); }

/// Signed distance from p to the proxy surface (positive on the normal side:
/// the plane's normal side, outside the sphere, cylinder, cone, torus tube
/// or blend tube).
double signed_distance(const Proxy& proxy, const Eigen::Vector3d& p);

/// Unit normal of the proxy at (the projection of) p, pointing to the
/// positive side. Points on an axis or centre get an arbitrary unit normal.
Eigen::Vector3d normal_at(const Proxy& proxy, const Eigen::Vector3d& p);

/// Closest point of the proxy surface to p.
Eigen::Vector3d project(const Proxy& proxy, const Eigen::Vector3d& p);

/// The proxy moved by `offset` (between the engine's centred frame and the
/// input's coordinates).
Proxy translated(const Proxy& proxy, const Eigen::Vector3d& offset);

/// Every proxy type, simplest first.
std::span<const ProxyType> all_proxy_types();

/// "plane", "sphere", "cylinder", "cone", "torus", "blend".
std::string_view type_name(const Proxy& proxy);
std::string_view type_name(ProxyType type);
/// The type of that name; empty for an unknown name.
std::optional<ProxyType> proxy_type_named(std::string_view name);
/// "planes", "spheres", "cylinders", "cones", "tori", "blends".
std::string_view type_plural(ProxyType type);

/// The phase of progressive partitioning (paper §3) that brings the type in:
/// 0 planes, 1 spheres, cylinders, cones and tori, 2 blends.
int proxy_type_phase(ProxyType type);

/// The paper's colour of the type (RGB): gray planes, red spheres, green
/// cylinders, blue blends; beyond the paper, orange cones and purple tori.
std::array<std::uint8_t, 3> type_colour(ProxyType type);

/// True when every parameter is finite, radii are positive (a torus's
/// major radius non-negative), axes have unit length and a cone's
/// half-angle is within its bounds.
bool is_valid(const Proxy& proxy);

}  // namespace hvsa
