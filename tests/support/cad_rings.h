// Tessellation of surfaces of revolution in rings, and of planar faces with
// circular holes, for the labelled CAD parts (cad_parts.cpp,
// cad_generator.cpp): a circle of radius rho always gets the same samples, so
// two patches meeting on it weld. Not part of the test API.
#pragma once
#include <Eigen/Core>
#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <vector>

#include "support/cad_builder.h"

namespace hvsa::test::cad {
using P2 = Eigen::Vector2d;  // (ρ, z) in a profile, (x, y) in a plane

inline double radians(double degrees) { return degrees * kPi / 180; }

// i-th of n + 1 evenly spaced values from lo to hi, the ends and the middle
// exact: seams computed by two patches, and the start of a holed face's
// boundary (its angle must be 0), agree.
inline double lin(double lo, double hi, int i, int n) {
  if (i == 0) return lo;
  if (i == n) return hi;
  if (2 * i == n) return (lo + hi) / 2;
  return lo + (hi - lo) * i / n;
}

// Samples of a circle of radius rho (one on the axis).
inline int ring_count(double rho, double res) {
  return rho > 0 ? std::max(6, static_cast<int>(std::lround(2 * kPi * rho * res))) : 1;
}

inline V ring_point(const P2& centre, double rho, double phi, double z) {
  return V(centre.x() + rho * std::cos(phi), centre.y() + rho * std::sin(phi), z);
}

inline double angle_of(const P2& d) {
  const double a = std::atan2(d.y(), d.x());
  return a < 0 ? a + 2 * kPi : a;
}

// n + 1 samples of the profile segment p → q, n from its length (at least
// `at_least`); ends exact.
inline std::vector<P2> line(const P2& p, const P2& q, double res, int at_least = 1) {
  const int n = segments((q - p).norm(), res, at_least);
  std::vector<P2> out;
  for (int k = 0; k <= n; ++k) out.emplace_back(lin(p.x(), q.x(), k, n), lin(p.y(), q.y(), k, n));
  return out;
}

// Samples of the profile arc centre + radius·(sin θ, cos θ) for θ from a0
// to a1, its ends given (a seam's or a pole's exact values).
inline std::vector<P2> arc(const P2& centre, double radius, double a0, double a1, const P2& start,
                    const P2& end, double res) {
  const int n = segments(radius * std::abs(a1 - a0), res, 2);
  std::vector<P2> out = {start};
  for (int k = 1; k < n; ++k) {
    const double a = a0 + (a1 - a0) * k / n;
    out.push_back(centre + radius * P2(std::sin(a), std::cos(a)));
  }
  out.push_back(end);
  return out;
}

// The surface of revolution about the vertical line through `centre` of the
// profile samples (ρ, z), each a ring of ring_count(ρ) samples at angles
// 2πj/count, consecutive rings zipped.
inline void revolve(Builder& b, const P2& centre, const std::vector<P2>& profile, double res) {
  std::vector<int> prev;
  std::vector<double> prev_angle;
  for (const P2& q : profile) {
    const int count = ring_count(q.x(), res);
    std::vector<int> ring(count);
    std::vector<double> angle(count);
    for (int j = 0; j < count; ++j) {
      angle[j] = 2 * kPi * j / count;
      ring[j] = b.vertex(count == 1 ? V(centre.x(), centre.y(), q.y()) : ring_point(centre, q.x(), angle[j], q.y()));
    }
    if (!prev.empty()) {
      if (count == 1) zip(b, ring, angle, prev, prev_angle);  // a pole must be zip's inner loop
      else zip(b, prev, prev_angle, ring, angle);
    }
    prev = std::move(ring);
    prev_angle = std::move(angle);
  }
}

// The plane z over the rectangle centre ± (hx, hy) minus the disk of radius
// rho about the centre: between the hole's circle (sampled as revolve's) and
// the rectangle's boundary (nx segments along x, ny along y, those of the
// box sides; ny even so that the boundary starts at angle 0 at
// (centre.x + hx, centre.y)), on rings blending the two star-shaped curves.
inline void holed_rectangle(Builder& b, const P2& centre, double hx, double hy, int nx, int ny, double z,
                     double rho, double res) {
  if (ny % 2) throw std::logic_error("holed_rectangle: odd ny");
  auto X = [&](int i) { return lin(centre.x() - hx, centre.x() + hx, i, nx); };
  auto Y = [&](int j) { return lin(centre.y() - hy, centre.y() + hy, j, ny); };
  std::vector<P2> edge;  // anticlockwise from angle 0
  for (int j = ny / 2; j < ny; ++j) edge.emplace_back(X(nx), Y(j));
  for (int i = nx; i > 0; --i) edge.emplace_back(X(i), Y(ny));
  for (int j = ny; j > 0; --j) edge.emplace_back(X(0), Y(j));
  for (int i = 0; i < nx; ++i) edge.emplace_back(X(i), Y(0));
  for (int j = 0; j < ny / 2; ++j) edge.emplace_back(X(nx), Y(j));
  const int outer = static_cast<int>(edge.size()), m = ring_count(rho, res);
  // The boundary at fraction u of its samples, linear in between.
  auto boundary = [&](double u) {
    const double s = u * outer;
    const int k = std::min(outer - 1, static_cast<int>(s));
    return P2(edge[k] + (s - k) * (edge[(k + 1) % outer] - edge[k]));
  };
  auto to_rectangle = [&](double phi) {  // distance from the centre to the boundary at angle phi
    const double cs = std::abs(std::cos(phi)), sn = std::abs(std::sin(phi));
    return cs * hy > sn * hx ? hx / cs : hy / sn;
  };
  const int rings = segments(0.5 * (std::min(hx, hy) + std::hypot(hx, hy)) - rho, res);
  std::vector<int> prev;
  std::vector<double> prev_angle;
  for (int k = 0; k <= rings; ++k) {
    const double s = double(k) / rings;
    const int count = k == 0 ? m : k == rings ? outer : static_cast<int>(std::lround(m + (outer - m) * s));
    std::vector<int> ring(count);
    std::vector<double> angle(count);
    for (int j = 0; j < count; ++j) {
      const double u = double(j) / count;
      if (k == 0) {
        angle[j] = 2 * kPi * u;
        ring[j] = b.vertex(ring_point(centre, rho, angle[j], z));
      } else if (k == rings) {
        angle[j] = j == 0 ? 0.0 : angle_of(edge[j] - centre);
        ring[j] = b.vertex(V(edge[j].x(), edge[j].y(), z));
      } else {
        const double phi = j == 0 ? 0.0 : (1 - s) * 2 * kPi * u + s * angle_of(boundary(u) - centre);
        angle[j] = phi;
        ring[j] = b.vertex(ring_point(centre, (1 - s) * rho + s * to_rectangle(phi), phi, z));
      }
      if (j > 0 && !(angle[j] > angle[j - 1])) throw std::logic_error("holed_rectangle: angles not ascending");
    }
    if (k > 0) zip(b, prev, prev_angle, ring, angle);
    prev = std::move(ring);
    prev_angle = std::move(angle);
  }
}

inline Plane axis_plane(int axis, double sign, double at) {
  V normal = V::Zero(), point = V::Zero();
  normal[axis] = sign;
  point[axis] = at;
  return Plane{point, normal};
}

// The four vertical sides of the box [x0, x1] × [y0, y1] × [z0, z1]: x0, x1,
// y0, y1, with nx, ny, nz segments along x, y, z.
inline void box_sides(Builder& b, double x0, double x1, double y0, double y1, double z0, double z1, int nx,
               int ny, int nz) {
  for (int s = 0; s < 2; ++s) {
    const double x = s ? x1 : x0;
    b.begin_surface(axis_plane(0, s ? 1 : -1, x), 0, 1);
    grid(b, ny, nz, [&](int i, int j) { return V(x, lin(y0, y1, i, ny), lin(z0, z1, j, nz)); });
  }
  for (int s = 0; s < 2; ++s) {
    const double y = s ? y1 : y0;
    b.begin_surface(axis_plane(1, s ? 1 : -1, y), 0, 1);
    grid(b, nx, nz, [&](int i, int j) { return V(lin(x0, x1, i, nx), y, lin(z0, z1, j, nz)); });
  }
}

// The cone about the vertical line through `centre` whose profile line
// passes through (ρ, z) = narrow and wide (the wider radius): its apex is
// beyond `narrow`, its axis points from there towards `wide`.
inline Cone cone_through(const P2& centre, const P2& narrow, const P2& wide) {
  const double dz = wide.y() - narrow.y(), dr = wide.x() - narrow.x();
  const double sign = dz > 0 ? 1 : -1;
  const double half_angle = std::atan2(dr, std::abs(dz));
  const double apex_z = narrow.y() - sign * narrow.x() / std::tan(half_angle);
  return Cone{V(centre.x(), centre.y(), apex_z), V(0, 0, sign), half_angle};
}

inline double frustum_volume(double h, double r0, double r1) { return kPi * h * (r0 * r0 + r0 * r1 + r1 * r1) / 3; }
inline double cap_volume(double R, double H) { return kPi * H * H * (3 * R - H) / 3; }

}  // namespace hvsa::test::cad
