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

using Proxy = std::variant<Plane, Sphere, Cylinder, Blend>;

enum class ProxyType { Plane = 0, Sphere = 1, Cylinder = 2, Blend = 3 };

inline ProxyType type_of(const Proxy& proxy) { return static_cast<ProxyType>(proxy.index()); }

/// Signed distance from p to the proxy surface (positive on the normal side:
/// the plane's normal side, outside the sphere, cylinder or blend tube).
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

/// "plane", "sphere", "cylinder", "blend".
std::string_view type_name(const Proxy& proxy);
std::string_view type_name(ProxyType type);
/// The type of that name; empty for an unknown name.
std::optional<ProxyType> proxy_type_named(std::string_view name);

/// The phase of progressive partitioning (paper §3) that brings the type in:
/// 0 planes, 1 spheres and cylinders, 2 blends.
int proxy_type_phase(ProxyType type);

/// The paper's colour of the type (RGB): gray planes, red spheres, green
/// cylinders, blue blends.
std::array<std::uint8_t, 3> type_colour(ProxyType type);

/// True when every parameter is finite and radii are positive.
bool is_valid(const Proxy& proxy);

}  // namespace hvsa
