#include "proxies/proxy_types.h"

#include <algorithm>

#include "proxies/blend.h"
#include "proxies/cone.h"
#include "proxies/cylinder.h"
#include "proxies/plane.h"
#include "proxies/sphere.h"
#include "proxies/torus.h"

namespace hvsa::detail {
namespace {

// Each alternative of the variant, at its index.
static_assert(std::is_same_v<std::variant_alternative_t<0, Proxy>, Plane>);
static_assert(std::is_same_v<std::variant_alternative_t<1, Proxy>, Sphere>);
static_assert(std::is_same_v<std::variant_alternative_t<2, Proxy>, Cylinder>);
static_assert(std::is_same_v<std::variant_alternative_t<3, Proxy>, Cone>);
static_assert(std::is_same_v<std::variant_alternative_t<4, Proxy>, Torus>);
static_assert(std::is_same_v<std::variant_alternative_t<5, Proxy>, Blend>);
static_assert(kProxyTypes == 6, "a new proxy type needs its entry in the table below");

template <class T>
std::optional<Proxy> wrap(std::optional<T> fitted) {
  if (!fitted) return std::nullopt;
  return Proxy(std::move(*fitted));
}

constexpr ProxyTypeTraits plane{
    .type = ProxyType::Plane, .name = "plane", .plural = "planes", .phase = 0, .colour = {160, 160, 160},
    // The L2 plane of the faces, oriented like the engine's.
    .polish = [](const FitInput& in, std::span<const int> faces, const Proxy& start,
                 const FitOptions&) -> std::optional<Proxy> {
      Plane p = fit_plane_l2(plane_moments(in.faces, faces));
      if (p.normal.dot(std::get<Plane>(start).normal) < 0) p.normal = -p.normal;
      return p;
    }};

constexpr ProxyTypeTraits sphere{
    .type = ProxyType::Sphere, .name = "sphere", .plural = "spheres", .phase = 1, .colour = {220, 40, 40},
    .generalises = type_bit(ProxyType::Plane),  // infinite radius
    .fit = [](const FitInput& in, std::span<const int> faces, const FitOptions& o) {
      return wrap(fit_sphere(in.faces, faces, o));
    },
    .refine = [](const FitInput& in, std::span<const int> faces, const Proxy& start,
                 const FitOptions&) -> std::optional<Proxy> {
      return refine_sphere(in.faces, faces, std::get<Sphere>(start));
    }};

constexpr ProxyTypeTraits cylinder{
    .type = ProxyType::Cylinder, .name = "cylinder", .plural = "cylinders", .phase = 1, .colour = {40, 180, 60},
    .needs_curvature = true,
    .generalises = type_bit(ProxyType::Plane),  // infinite radius
    .fit = [](const FitInput& in, std::span<const int> faces, const FitOptions& o) {
      return wrap(fit_cylinder(in.faces, faces, in.least_curvature, o));
    },
    .refine = [](const FitInput& in, std::span<const int> faces, const Proxy& start,
                 const FitOptions& o) -> std::optional<Proxy> {
      return refine_cylinder(in.faces, faces, std::get<Cylinder>(start), o);
    }};

constexpr ProxyTypeTraits cone{
    .type = ProxyType::Cone, .name = "cone", .plural = "cones", .phase = 2, .colour = {240, 150, 30},
    // Half-angle 90° (a plane), 0° with the apex at infinity (a cylinder).
    .generalises = type_bit(ProxyType::Plane) | type_bit(ProxyType::Cylinder),
    .fit = [](const FitInput& in, std::span<const int> faces, const FitOptions& o) {
      return wrap(fit_cone(in.faces, faces, o));
    },
    .refine = [](const FitInput& in, std::span<const int> faces, const Proxy& start,
                 const FitOptions& o) -> std::optional<Proxy> {
      return detail::refine_cone(in.faces, faces, std::get<Cone>(start), o);
    }};

constexpr ProxyTypeTraits torus{
    .type = ProxyType::Torus, .name = "torus", .plural = "tori", .phase = 2, .colour = {150, 60, 190},
    // R = 0: a sphere; R → ∞: a cylinder; r → ∞ with the meridian's arc
    // tilted: a cone; both → ∞: a plane.
    .generalises = type_bit(ProxyType::Plane) | type_bit(ProxyType::Sphere) | type_bit(ProxyType::Cylinder) |
                   type_bit(ProxyType::Cone),
    .fit = [](const FitInput& in, std::span<const int> faces, const FitOptions& o) {
      return wrap(fit_torus(in.faces, faces, o));
    },
    .refine = [](const FitInput& in, std::span<const int> faces, const Proxy& start,
                 const FitOptions& o) -> std::optional<Proxy> {
      return detail::refine_torus(in.faces, faces, std::get<Torus>(start), o);
    },
    .grows_from = type_bit(ProxyType::Cylinder),
    .grow = [](const FitInput& in, std::span<const int> faces, const Proxy& simpler,
               const FitOptions& o) { return wrap(detail::torus_from_cylinder(in.faces, faces, std::get<Cylinder>(simpler), o)); }};

// Levenberg–Marquardt steps of a blend refined from a blend already refined
// to nearly the same faces (instead of FitOptions::blend_refine_iterations).
constexpr int kWarmBlendIterations = 5;

constexpr ProxyTypeTraits blend{
    .type = ProxyType::Blend, .name = "blend", .plural = "blends", .phase = 3, .colour = {50, 80, 220},
    .costly = true,
    .polished = false,
    // A straight path: a cylinder; a circle: a torus (and so a cone); a
    // point: a sphere; infinite radius: a plane.
    .generalises = type_bit(ProxyType::Plane) | type_bit(ProxyType::Sphere) | type_bit(ProxyType::Cylinder) |
                   type_bit(ProxyType::Cone) | type_bit(ProxyType::Torus),
    .fit = [](const FitInput& in, std::span<const int> faces, const FitOptions& o) {
      return wrap(fit_blend(in.faces, faces, o));
    },
    .warm_start = [](FitOptions& o) {
      o.blend_refine_iterations = std::min(o.blend_refine_iterations, kWarmBlendIterations);
    },
    .refine = [](const FitInput& in, std::span<const int> faces, const Proxy& start,
                 const FitOptions& o) { return wrap(refine_blend(in.faces, faces, std::get<Blend>(start), o)); },
    .grows_from = type_bit(ProxyType::Cylinder),
    .grow = [](const FitInput& in, std::span<const int> faces, const Proxy& simpler,
               const FitOptions& o) { return wrap(detail::blend_from_cylinder(in.faces, faces, std::get<Cylinder>(simpler), o)); }};

constexpr std::array<ProxyTypeTraits, kProxyTypes> table{plane, sphere, cylinder, cone, torus, blend};

constexpr bool in_variant_order() {
  for (int i = 0; i < kProxyTypes; ++i)
    if (static_cast<int>(table[i].type) != i) return false;
  return true;
}
static_assert(in_variant_order(), "the table's entries follow the variant's order");

}  // namespace

const std::array<ProxyTypeTraits, kProxyTypes>& proxy_types() { return table; }

}  // namespace hvsa::detail
