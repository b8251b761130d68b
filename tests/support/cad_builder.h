// Building blocks of the labelled CAD meshes (cad_shapes.cpp, cad_parts.cpp):
// a welding, self-orienting triangle collector and the tessellation helpers
// both files share. Not part of the test API.
#pragma once
#include <Eigen/Core>
#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <functional>
#include <stdexcept>
#include <string>
#include <unordered_map>
#include <utility>
#include <vector>

#include "support/cad_shapes.h"

namespace hvsa::test::cad {

using V = Eigen::Vector3d;
inline constexpr double kPi = 3.14159265358979323846;

// Segments for a length at `res` segments per unit length.
inline int segments(double length, double res, int at_least = 1) {
  return std::max(at_least, static_cast<int>(std::lround(length * res)));
}

// Collects vertices (welded across patches by position) and triangles
// (oriented by the current patch's outward normal).
class Builder {
 public:
  explicit Builder(std::string name) { out_.name = std::move(name); }

  // A patch on the analytic surface `proxy`, labelled `type` (which may
  // differ from the proxy's, see LabelledMesh::patch_proxy). `orientation`
  // as LabelledMesh::patch_orientation; `outward` orients the triangles.
  void begin_patch(ProxyType type, double radius, Proxy proxy, int orientation,
                   std::function<V(const V&)> outward, std::function<double(const V&)> distance) {
    out_.patch_type.push_back(type);
    out_.patch_radius.push_back(radius);
    out_.patch_proxy.push_back(std::move(proxy));
    out_.patch_orientation.push_back(orientation);
    out_.patch_distance.push_back(std::move(distance));
    outward_ = std::move(outward);
  }

  // A patch of the proxy's own type, its outward normal and distance taken
  // from the proxy.
  void begin_surface(const Proxy& proxy, double radius, int orientation) {
    begin_patch(
        type_of(proxy), radius, proxy, orientation,
        [proxy, orientation](const V& p) { return V(orientation * normal_at(proxy, p)); },
        [proxy](const V& p) { return std::abs(signed_distance(proxy, p)); });
  }

  // The vertex at p: an existing one within kWeld of p (a seam sample that
  // the neighbouring patch computed by its own formula), or a new one.
  int vertex(const V& p) {
    const std::array<std::int64_t, 3> c = cell(p);
    for (int dx = -1; dx <= 1; ++dx)
      for (int dy = -1; dy <= 1; ++dy)
        for (int dz = -1; dz <= 1; ++dz) {
          const auto it = cells_.find(Key{c[0] + dx, c[1] + dy, c[2] + dz});
          if (it != cells_.end() && (out_.mesh.positions[it->second] - p).norm() <= kWeld)
            return it->second;
        }
    const int id = static_cast<int>(out_.mesh.positions.size());
    out_.mesh.positions.push_back(p);
    if (!cells_.emplace(Key{c[0], c[1], c[2]}, id).second)
      throw std::logic_error(out_.name + ": two distinct vertices in one weld cell");
    return id;
  }

  void triangle(int a, int b, int c) {
    if (a == b || b == c || a == c) throw std::logic_error(out_.name + ": degenerate triangle");
    const auto& P = out_.mesh.positions;
    const V n = (P[b] - P[a]).cross(P[c] - P[a]);
    if (!(n.norm() > 0)) throw std::logic_error(out_.name + ": zero-area triangle");
    const V g = (P[a] + P[b] + P[c]) / 3.0;
    if (n.dot(outward_(g)) < 0) std::swap(b, c);
    out_.mesh.triangles.push_back({a, b, c});
    out_.patch.push_back(static_cast<int>(out_.patch_type.size()) - 1);
  }

  LabelledMesh finish(double area, double volume) {
    out_.exact_area = area;
    out_.exact_volume = volume;
    return std::move(out_);
  }

 private:
  static constexpr double kCell = 1e-7, kWeld = 1e-9;
  struct Key {
    std::int64_t x, y, z;
    bool operator==(const Key&) const = default;
  };
  struct KeyHash {
    std::size_t operator()(const Key& k) const {
      std::uint64_t h = static_cast<std::uint64_t>(k.x) * 0x9E3779B97F4A7C15ull;
      h ^= static_cast<std::uint64_t>(k.y) + 0x7F4A7C159E3779B9ull + (h << 6) + (h >> 2);
      h ^= static_cast<std::uint64_t>(k.z) + 0x94D049BB133111EBull + (h << 6) + (h >> 2);
      return static_cast<std::size_t>(h);
    }
  };
  static std::array<std::int64_t, 3> cell(const V& p) {
    return {std::llround(p.x() / kCell), std::llround(p.y() / kCell), std::llround(p.z() / kCell)};
  }

  LabelledMesh out_;
  std::function<V(const V&)> outward_;
  std::unordered_map<Key, int, KeyHash> cells_;
};

// (nu+1) × (nv+1) samples point(i, j), two triangles per cell.
template <class F>
void grid(Builder& b, int nu, int nv, F&& point) {
  std::vector<int> id((nu + 1) * (nv + 1));
  for (int j = 0; j <= nv; ++j)
    for (int i = 0; i <= nu; ++i) id[j * (nu + 1) + i] = b.vertex(point(i, j));
  auto at = [&](int i, int j) { return id[j * (nu + 1) + i]; };
  for (int j = 0; j < nv; ++j)
    for (int i = 0; i < nu; ++i) {
      b.triangle(at(i, j), at(i + 1, j), at(i + 1, j + 1));
      b.triangle(at(i, j), at(i + 1, j + 1), at(i, j + 1));
    }
}

// The band between two closed loops around a common centre, each given by
// its vertex ids and their angles (ascending in [0, 2π), the first at 0).
// A loop of one vertex is a centre: the band is then a fan (the centre must
// be the `inner` loop).
inline void zip(Builder& b, const std::vector<int>& inner, const std::vector<double>& inner_angle,
                const std::vector<int>& outer, const std::vector<double>& outer_angle) {
  const int n = static_cast<int>(inner.size()), m = static_cast<int>(outer.size());
  auto angle = [](const std::vector<double>& a, int i) {
    const int size = static_cast<int>(a.size());
    return i < size ? a[i] : a[i - size] + 2 * kPi;
  };
  int i = n == 1 ? 1 : 0, j = 0;  // a centre has no edge of its own to walk
  while (i < n || j < m) {
    const bool inner_next =
        n > 1 && i < n && (j == m || angle(inner_angle, i + 1) <= angle(outer_angle, j + 1));
    if (inner_next) {
      b.triangle(inner[i % n], inner[(i + 1) % n], outer[j % m]);
      ++i;
    } else {
      b.triangle(inner[i % n], outer[(j + 1) % m], outer[j % m]);
      ++j;
    }
  }
}

inline V on_circle(double radius, double phi, double z) {
  return V(radius * std::cos(phi), radius * std::sin(phi), z);
}

}  // namespace hvsa::test::cad
