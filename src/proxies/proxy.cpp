#include "hvsa/proxy.h"

#include <cmath>

#include "proxies/bspline.h"
#include "proxies/proxy_types.h"

namespace hvsa {
namespace {
template <class... Ts>
struct overloaded : Ts... {
  using Ts::operator()...;
};
template <class... Ts>
overloaded(Ts...) -> overloaded<Ts...>;

// p − c with the component along the unit axis removed.
Eigen::Vector3d radial(const Cylinder& c, const Eigen::Vector3d& p) {
  const Eigen::Vector3d v = p - c.point;
  return v - c.axis * c.axis.dot(v);
}

// Coordinates of p about an axis line: h along the unit axis, the radial
// offset w (⟂ axis) and its length ρ.
struct AxisCoordinates {
  double h;
  Eigen::Vector3d w;
  double rho;
};
AxisCoordinates about_axis(const Eigen::Vector3d& origin, const Eigen::Vector3d& axis,
                           const Eigen::Vector3d& p) {
  const Eigen::Vector3d v = p - origin;
  const double h = axis.dot(v);
  const Eigen::Vector3d w = v - axis * h;
  return {h, w, w.norm()};
}

// The cone in the half-plane of p: the signed distance to the ray
// t(cos θ, sin θ), t ≥ 0, and the unit normal there (see proxy.h).
struct ConeFoot {
  double distance;
  Eigen::Vector3d normal;
};
ConeFoot cone_foot(const Cone& c, const Eigen::Vector3d& p) {
  const AxisCoordinates q = about_axis(c.apex, c.axis, p);
  const double cs = std::cos(c.half_angle), sn = std::sin(c.half_angle);
  const double across = q.rho * cs - q.h * sn;  // signed distance to the generator's line
  // Radial unit vector; on the axis every direction is as near: pick one.
  const Eigen::Vector3d radial = q.rho > 0 ? Eigen::Vector3d(q.w / q.rho) : c.axis.unitOrthogonal();
  if (q.h * cs + q.rho * sn >= 0) return {across, radial * cs - c.axis * sn};
  // Beyond the apex: the apex is nearest, and the point is outside.
  const Eigen::Vector3d v = p - c.apex;
  const double len = v.norm();
  return {len, len > 0 ? Eigen::Vector3d(v / len) : Eigen::Vector3d(radial * cs - c.axis * sn)};
}

Eigen::Vector3d unit_or_any(const Eigen::Vector3d& v, const Eigen::Vector3d& fallback_axis) {
  const double n = v.norm();
  if (n > 0) return v / n;
  return fallback_axis.unitOrthogonal();
}
}  // namespace

double signed_distance(const Proxy& proxy, const Eigen::Vector3d& p) {
  return std::visit(
      overloaded{[&](const Plane& s) { return s.normal.dot(p - s.point); },
                 [&](const Sphere& s) { return (p - s.center).norm() - s.radius; },
                 [&](const Cylinder& s) { return radial(s, p).norm() - s.radius; },
                 [&](const Cone& s) { return cone_foot(s, p).distance; },
                 [&](const Torus& s) {
                   const AxisCoordinates q = about_axis(s.center, s.axis, p);
                   return std::hypot(q.rho - s.major_radius, q.h) - s.minor_radius;
                 },
                 [&](const Blend& s) {
                   return detail::closest_on_extended_curve(s.control, p).distance - s.radius;
                 }},
      proxy);
}

Eigen::Vector3d normal_at(const Proxy& proxy, const Eigen::Vector3d& p) {
  return std::visit(
      overloaded{[&](const Plane& s) -> Eigen::Vector3d { return s.normal; },
                 [&](const Sphere& s) -> Eigen::Vector3d {
                   return unit_or_any(p - s.center, Eigen::Vector3d::UnitZ());
                 },
                 [&](const Cylinder& s) -> Eigen::Vector3d { return unit_or_any(radial(s, p), s.axis); },
                 [&](const Cone& s) -> Eigen::Vector3d { return cone_foot(s, p).normal; },
                 [&](const Torus& s) -> Eigen::Vector3d {
                   const AxisCoordinates q = about_axis(s.center, s.axis, p);
                   // The nearest point of the centre circle, in the plane of p and the axis.
                   const Eigen::Vector3d radial =
                       q.rho > 0 ? Eigen::Vector3d(q.w / q.rho) : s.axis.unitOrthogonal();
                   const Eigen::Vector3d off = p - (s.center + s.major_radius * radial);
                   return unit_or_any(off, s.axis.cross(radial));
                 },
                 [&](const Blend& s) -> Eigen::Vector3d {
                   const auto c = detail::closest_on_extended_curve(s.control, p);
                   return unit_or_any(p - c.point, Eigen::Vector3d::UnitZ());
                 }},
      proxy);
}

Eigen::Vector3d project(const Proxy& proxy, const Eigen::Vector3d& p) {
  return p - signed_distance(proxy, p) * normal_at(proxy, p);
}

Proxy translated(const Proxy& proxy, const Eigen::Vector3d& offset) {
  return std::visit(overloaded{[&](const Plane& s) -> Proxy { return Plane{s.point + offset, s.normal}; },
                               [&](const Sphere& s) -> Proxy { return Sphere{s.center + offset, s.radius}; },
                               [&](const Cylinder& s) -> Proxy {
                                 return Cylinder{s.point + offset, s.axis, s.radius};
                               },
                               [&](const Cone& s) -> Proxy {
                                 return Cone{s.apex + offset, s.axis, s.half_angle};
                               },
                               [&](const Torus& s) -> Proxy {
                                 return Torus{s.center + offset, s.axis, s.major_radius, s.minor_radius};
                               },
                               [&](const Blend& s) -> Proxy {
                                 Blend b = s;
                                 for (auto& c : b.control) c += offset;
                                 return b;
                               }},
                    proxy);
}

std::span<const ProxyType> all_proxy_types() {
  static const std::array<ProxyType, detail::kProxyTypes> types = [] {
    std::array<ProxyType, detail::kProxyTypes> t{};
    for (int i = 0; i < detail::kProxyTypes; ++i) t[i] = detail::proxy_types()[i].type;
    return t;
  }();
  return types;
}

std::string_view type_name(ProxyType type) { return detail::traits(type).name; }
std::string_view type_plural(ProxyType type) { return detail::traits(type).plural; }

std::optional<ProxyType> proxy_type_named(std::string_view name) {
  for (const auto& t : detail::proxy_types())
    if (t.name == name) return t.type;
  return std::nullopt;
}

int proxy_type_phase(ProxyType type) { return detail::traits(type).phase; }

std::array<std::uint8_t, 3> type_colour(ProxyType type) { return detail::traits(type).colour; }

std::string_view type_name(const Proxy& proxy) { return type_name(type_of(proxy)); }

bool is_valid(const Proxy& proxy) {
  return std::visit(
      overloaded{[](const Plane& s) {
                   return s.point.allFinite() && s.normal.allFinite() &&
                          std::abs(s.normal.squaredNorm() - 1) < 1e-9;
                 },
                 [](const Sphere& s) {
                   return s.center.allFinite() && std::isfinite(s.radius) && s.radius > 0;
                 },
                 [](const Cylinder& s) {
                   return s.point.allFinite() && s.axis.allFinite() &&
                          std::abs(s.axis.squaredNorm() - 1) < 1e-9 && std::isfinite(s.radius) && s.radius > 0;
                 },
                 [](const Cone& s) {
                   return s.apex.allFinite() && s.axis.allFinite() &&
                          std::abs(s.axis.squaredNorm() - 1) < 1e-9 &&
                          s.half_angle >= kMinConeHalfAngle && s.half_angle <= kMaxConeHalfAngle;
                 },
                 [](const Torus& s) {
                   return s.center.allFinite() && s.axis.allFinite() &&
                          std::abs(s.axis.squaredNorm() - 1) < 1e-9 && std::isfinite(s.major_radius) &&
                          s.major_radius >= 0 && std::isfinite(s.minor_radius) && s.minor_radius > 0;
                 },
                 [](const Blend& s) {
                   if (s.control.size() < 3 || !std::isfinite(s.radius) || !(s.radius > 0)) return false;
                   for (const auto& c : s.control)
                     if (!c.allFinite()) return false;
                   return true;
                 }},
      proxy);
}

}  // namespace hvsa
