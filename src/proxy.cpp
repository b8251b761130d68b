#include "hvsa/proxy.h"

namespace hvsa {
namespace {
template <class... Ts>
struct overloaded : Ts... {
  using Ts::operator()...;
};
template <class... Ts>
overloaded(Ts...) -> overloaded<Ts...>;
}  // namespace

double signed_distance(const Proxy& proxy, const Eigen::Vector3d& p) {
  return std::visit(overloaded{[&](const Plane& pl) { return pl.normal.dot(p - pl.point); }},
                    proxy);
}

Eigen::Vector3d normal_at(const Proxy& proxy, const Eigen::Vector3d&) {
  return std::visit(overloaded{[&](const Plane& pl) -> Eigen::Vector3d { return pl.normal; }},
                    proxy);
}

Eigen::Vector3d project(const Proxy& proxy, const Eigen::Vector3d& p) {
  return std::visit(overloaded{[&](const Plane& pl) -> Eigen::Vector3d {
                      return p - pl.normal * pl.normal.dot(p - pl.point);
                    }},
                    proxy);
}

Proxy translated(const Proxy& proxy, const Eigen::Vector3d& offset) {
  return std::visit(overloaded{[&](const Plane& pl) -> Proxy {
                      return Plane{pl.point + offset, pl.normal};
                    }},
                    proxy);
}

std::string_view type_name(const Proxy& proxy) {
  return std::visit(overloaded{[](const Plane&) { return std::string_view("plane"); }}, proxy);
}

}  // namespace hvsa
