// Shape proxies. A proxy answers two questions, the signed distance of a point
// and the unit normal at a point (paper §3, "Modified Metrics"); fitting lives
// in fit.h. New types are added to the variant and the compiler lists every
// std::visit that must learn them; the partitioning never changes.
#pragma once
#include <Eigen/Core>
#include <Eigen/Geometry>
#include <string_view>
#include <variant>

namespace hvsa {

/// The plane {x : normal·(x - point) = 0}; `normal` has unit length.
struct Plane {
  Eigen::Vector3d point = Eigen::Vector3d::Zero();
  Eigen::Vector3d normal = Eigen::Vector3d::UnitZ();
};

using Proxy = std::variant<Plane>;

/// Signed distance from p to the proxy surface (positive on the normal side).
double signed_distance(const Proxy& proxy, const Eigen::Vector3d& p);

/// Unit normal of the proxy at (the projection of) p.
Eigen::Vector3d normal_at(const Proxy& proxy, const Eigen::Vector3d& p);

/// Closest point of the proxy surface to p.
Eigen::Vector3d project(const Proxy& proxy, const Eigen::Vector3d& p);

/// The proxy moved by `offset` (used to go between the engine's centred frame
/// and the input's coordinates).
Proxy translated(const Proxy& proxy, const Eigen::Vector3d& offset);

/// "plane", "sphere", ...
std::string_view type_name(const Proxy& proxy);

}  // namespace hvsa
