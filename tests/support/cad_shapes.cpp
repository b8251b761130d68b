#include "support/cad_shapes.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <fstream>
#include <stdexcept>
#include <utility>

#include "support/cad_builder.h"
#include "support/shapes.h"

namespace hvsa::test {
namespace {

using namespace cad;

// One eighth of the sphere |x − centre| = r, in the octant of `sign` (±1 per
// axis), as a triangular grid with n segments on each of its three boundary
// arcs. Barycentric sample (i, j, k), i + j + k = n, maps to the direction
// (sin(πi/2n), sin(πj/2n), sin(πk/2n)), normalised: on each boundary arc
// (one index 0) that is already a unit vector at uniform angular steps of
// π/2n, so the arcs match quarter-circles sampled uniformly in angle.
void sphere_octant(Builder& b, const V& centre, double r, const V& sign, int n) {
  auto point = [&](int i, int j) {
    const int k = n - i - j;
    const double s = 0.5 * kPi / n;
    const V d = V(std::sin(s * i), std::sin(s * j), std::sin(s * k)).normalized();
    return V(centre + r * d.cwiseProduct(sign));
  };
  std::vector<std::vector<int>> id(n + 1);
  for (int i = 0; i <= n; ++i)
    for (int j = 0; i + j <= n; ++j) id[i].push_back(b.vertex(point(i, j)));
  for (int i = 0; i < n; ++i)
    for (int j = 0; i + j < n; ++j) {
      b.triangle(id[i][j], id[i + 1][j], id[i][j + 1]);
      if (i + j + 1 < n) b.triangle(id[i + 1][j], id[i + 1][j + 1], id[i][j + 1]);
    }
}

// Planar disk of radius R at height z, bounded by the m samples at angles
// 2πj/m (those of a cylinder side), from concentric rings.
void disk(Builder& b, double R, double z, int m, int rings) {
  std::vector<int> prev = {b.vertex(V(0, 0, z))};
  std::vector<double> prev_angle = {0.0};
  for (int k = 1; k <= rings; ++k) {
    const int count =
        k == rings ? m : std::max(3, static_cast<int>(std::lround(double(m) * k / rings)));
    std::vector<int> ring(count);
    std::vector<double> angle(count);
    for (int j = 0; j < count; ++j) {
      angle[j] = 2 * kPi * j / count;
      ring[j] = b.vertex(on_circle(R * k / rings, angle[j], z));
    }
    zip(b, prev, prev_angle, ring, angle);
    prev = std::move(ring);
    prev_angle = std::move(angle);
  }
}

// Side of the cylinder of radius R around z between z0 and z1: m samples
// around (angles 2πj/m), rows rows.
void cylinder_side(Builder& b, double R, double z0, double z1, int m, int rows) {
  grid(b, m, rows, [&](int i, int j) { return on_circle(R, 2 * kPi * i / m, z0 + (z1 - z0) * j / rows); });
}

V radial_z(const V& p) { return V(p.x(), p.y(), 0); }

std::function<double(const V&)> plane_distance(const V& point, const V& normal) {
  return [point, normal](const V& p) { return std::abs(normal.dot(p - point)); };
}
std::function<double(const V&)> sphere_distance(const V& centre, double r) {
  return [centre, r](const V& p) { return std::abs((p - centre).norm() - r); };
}
// Cylinder through `point` with unit `axis`.
std::function<double(const V&)> cylinder_distance(const V& point, const V& axis, double r) {
  return [point, axis, r](const V& p) {
    const V v = p - point;
    return std::abs((v - axis * axis.dot(v)).norm() - r);
  };
}

}  // namespace

LabelledMesh rounded_box(double a, double b, double c, double r, double res) {
  if (!(r > 0) || !(2 * r < std::min({a, b, c}))) throw std::invalid_argument("rounded_box: bad radius");
  // Half extents of the inner box whose offset by r is the solid.
  const V H(a / 2 - r, b / 2 - r, c / 2 - r);
  const std::array<int, 3> N = {segments(2 * H.x(), res), segments(2 * H.y(), res),
                                segments(2 * H.z(), res)};
  const int na = segments(0.5 * kPi * r, res, 2);
  Builder bld("rounded_box");
  auto lerp = [&](int axis, int i) { return -H[axis] + 2 * H[axis] * i / N[axis]; };

  // 6 planes: x = ±a/2, y = ±b/2, z = ±c/2.
  for (int d = 0; d < 3; ++d)
    for (double s : {-1.0, 1.0}) {
      const int u = (d + 1) % 3, v = (d + 2) % 3;
      V normal = V::Zero();
      normal[d] = s;
      V point = V::Zero();
      point[d] = s * (H[d] + r);
      bld.begin_patch(ProxyType::Plane, 0, Plane{point, normal}, 1, [normal](const V&) { return normal; },
                      plane_distance(point, normal));
      grid(bld, N[u], N[v], [&](int i, int j) {
        V p;
        p[d] = s * (H[d] + r);
        p[u] = lerp(u, i);
        p[v] = lerp(v, j);
        return p;
      });
    }
  // 12 quarter-cylinders along the edges of the inner box.
  for (int d = 0; d < 3; ++d)
    for (double su : {-1.0, 1.0})
      for (double sv : {-1.0, 1.0}) {
        const int u = (d + 1) % 3, v = (d + 2) % 3;
        V axis = V::Zero(), point = V::Zero();
        axis[d] = 1;
        point[u] = su * H[u];
        point[v] = sv * H[v];
        bld.begin_patch(ProxyType::Cylinder, r, Cylinder{point, axis, r}, 1,
                        [point, axis](const V& p) {
                          const V w = p - point;
                          return V(w - axis * axis.dot(w));
                        },
                        cylinder_distance(point, axis, r));
        grid(bld, N[d], na, [&](int i, int j) {
          const double th = 0.5 * kPi * j / na;
          V p;
          p[d] = lerp(d, i);
          p[u] = su * (H[u] + r * std::cos(th));
          p[v] = sv * (H[v] + r * std::sin(th));
          return p;
        });
      }
  // 8 sphere octants at the corners of the inner box.
  for (double sx : {-1.0, 1.0})
    for (double sy : {-1.0, 1.0})
      for (double sz : {-1.0, 1.0}) {
        const V sign(sx, sy, sz), centre = H.cwiseProduct(sign);
        bld.begin_patch(ProxyType::Sphere, r, Sphere{centre, r}, 1,
                        [centre](const V& p) { return V(p - centre); }, sphere_distance(centre, r));
        sphere_octant(bld, centre, r, sign, na);
      }
  const double flat = H.x() * H.y() + H.x() * H.z() + H.y() * H.z();
  const double edges = H.x() + H.y() + H.z();
  const double area = 8 * flat + 4 * kPi * r * edges + 4 * kPi * r * r;
  const double volume = 8 * H.x() * H.y() * H.z() + 8 * r * flat + 2 * kPi * r * r * edges +
                        4.0 / 3.0 * kPi * r * r * r;
  return bld.finish(area, volume);
}

LabelledMesh capped_cylinder(double r, double h, double res) {
  const int m = segments(2 * kPi * r, res, 3), rows = segments(h, res), rings = segments(r, res);
  Builder bld("capped_cylinder");
  bld.begin_patch(ProxyType::Cylinder, r, Cylinder{V::Zero(), V::UnitZ(), r}, 1, radial_z,
                  cylinder_distance(V::Zero(), V::UnitZ(), r));
  cylinder_side(bld, r, -h / 2, h / 2, m, rows);
  for (double s : {-1.0, 1.0}) {
    const V normal(0, 0, s);
    bld.begin_patch(ProxyType::Plane, 0, Plane{V(0, 0, s * h / 2), normal}, 1,
                    [normal](const V&) { return normal; }, plane_distance(V(0, 0, s * h / 2), normal));
    disk(bld, r, s * h / 2, m, rings);
  }
  return bld.finish(2 * kPi * r * h + 2 * kPi * r * r, kPi * r * r * h);
}

LabelledMesh ball_ended_rod(double r, double length, double res) {
  const int na = segments(0.5 * kPi * r, res, 2), m = 4 * na, rows = segments(length, res);
  Builder bld("ball_ended_rod");
  bld.begin_patch(ProxyType::Cylinder, r, Cylinder{V::Zero(), V::UnitZ(), r}, 1, radial_z,
                  cylinder_distance(V::Zero(), V::UnitZ(), r));
  cylinder_side(bld, r, -length / 2, length / 2, m, rows);
  for (double sz : {-1.0, 1.0}) {
    const V centre(0, 0, sz * length / 2);
    bld.begin_patch(ProxyType::Sphere, r, Sphere{centre, r}, 1,
                    [centre](const V& p) { return V(p - centre); }, sphere_distance(centre, r));
    for (double sx : {-1.0, 1.0})
      for (double sy : {-1.0, 1.0}) sphere_octant(bld, centre, r, V(sx, sy, sz), na);
  }
  return bld.finish(2 * kPi * r * length + 4 * kPi * r * r,
                    kPi * r * r * length + 4.0 / 3.0 * kPi * r * r * r);
}

LabelledMesh filleted_boss(double w, double t, double rb, double hb, double rf, double res) {
  if (!(rb > 0 && rf > 0 && rb + rf < w && rf < hb && t > 0))
    throw std::invalid_argument("filleted_boss: bad dimensions");
  int ns = segments(2 * w, res, 2);
  ns += ns % 2;  // (w, 0) must be a sample of the side x = w: the top's rings start there
  const int nt = segments(t, res), m = segments(2 * kPi * rb, res, 8);
  const int nf = segments(0.5 * kPi * rf, res, 2), nb = segments(hb - rf, res);
  const double rho = rb + rf;  // inner radius of the plate top
  Builder bld("filleted_boss");
  auto lerp = [&](int i) { return -w + 2 * w * i / ns; };

  // Plate bottom z = 0 and the four sides.
  bld.begin_patch(ProxyType::Plane, 0, Plane{V::Zero(), V(0, 0, -1)}, 1,
                  [](const V&) { return V(0, 0, -1); }, plane_distance(V::Zero(), V(0, 0, -1)));
  grid(bld, ns, ns, [&](int i, int j) { return V(lerp(i), lerp(j), 0); });
  for (int d = 0; d < 2; ++d)
    for (double s : {-1.0, 1.0}) {
      V normal = V::Zero();
      normal[d] = s;
      bld.begin_patch(ProxyType::Plane, 0, Plane{s * w * normal.cwiseAbs(), normal}, 1,
                      [normal](const V&) { return normal; },
                      plane_distance(s * w * normal.cwiseAbs(), normal));
      grid(bld, ns, nt, [&](int i, int j) {
        V p(0, 0, t * j / nt);
        p[d] = s * w;
        p[1 - d] = lerp(i);
        return p;
      });
    }

  // Plate top z = t: between the circle of radius rho (m samples at 2πj/m)
  // and the square boundary (4·ns samples, those of the sides), on rings
  // that blend the two star-shaped curves.
  bld.begin_patch(ProxyType::Plane, 0, Plane{V(0, 0, t), V(0, 0, 1)}, 1,
                  [](const V&) { return V(0, 0, 1); }, plane_distance(V(0, 0, t), V(0, 0, 1)));
  {
    const int outer = 4 * ns;
    // Point of the square's boundary at arc length 8w·u, from (w, 0) anticlockwise.
    auto square = [&](double u) {
      const double l = 8 * w * u;
      if (l < w) return Eigen::Vector2d(w, l);
      if (l < 3 * w) return Eigen::Vector2d(w - (l - w), w);
      if (l < 5 * w) return Eigen::Vector2d(-w, w - (l - 3 * w));
      if (l < 7 * w) return Eigen::Vector2d(-w + (l - 5 * w), -w);
      return Eigen::Vector2d(w, -w + (l - 7 * w));
    };
    auto angle_of = [](const Eigen::Vector2d& q) {
      const double a = std::atan2(q.y(), q.x());
      return a < 0 ? a + 2 * kPi : a;
    };
    const int rings = segments(0.5 * (1 + std::sqrt(2.0)) * w - rho, res);
    std::vector<int> prev;
    std::vector<double> prev_angle;
    for (int k = 0; k <= rings; ++k) {
      const double s = double(k) / rings;
      const int count = k == 0       ? m
                        : k == rings ? outer
                                     : static_cast<int>(std::lround(m + (outer - m) * s));
      std::vector<int> ring(count);
      std::vector<double> angle(count);
      for (int j = 0; j < count; ++j) {
        const double u = double(j) / count;
        if (k == 0) {
          angle[j] = 2 * kPi * u;
          ring[j] = bld.vertex(on_circle(rho, angle[j], t));
        } else if (k == rings) {
          const Eigen::Vector2d q = square(u);
          angle[j] = angle_of(q);
          ring[j] = bld.vertex(V(q.x(), q.y(), t));
        } else {
          const double phi = (1 - s) * 2 * kPi * u + s * angle_of(square(u));
          const double to_square = w / std::max(std::abs(std::cos(phi)), std::abs(std::sin(phi)));
          angle[j] = phi;
          ring[j] = bld.vertex(on_circle((1 - s) * rho + s * to_square, phi, t));
        }
      }
      if (k > 0) zip(bld, prev, prev_angle, ring, angle);
      prev = std::move(ring);
      prev_angle = std::move(angle);
    }
  }

  // Fillet: the ball's centre runs on the circle of radius rho at height t + rf;
  // α = 0 touches the boss side, α = π/2 the plate top. The solid's outward
  // normal points to the ball's centre (concave).
  {
    const double zc = t + rf;
    auto centre_of = [rho, zc](const V& p) {
      const double phi = std::atan2(p.y(), p.x());
      return on_circle(rho, phi, zc);
    };
    // A ball rolled around a circle sweeps a torus: labelled Torus, the
    // solid outside the tube.
    bld.begin_patch(ProxyType::Torus, rf, Torus{V(0, 0, zc), V::UnitZ(), rho, rf}, -1, [centre_of](const V& p) { return V(centre_of(p) - p); },
                    [rho, zc, rf](const V& p) {
                      const double q = std::hypot(p.x(), p.y()) - rho, z = p.z() - zc;
                      return std::abs(std::hypot(q, z) - rf);
                    });
    grid(bld, m, nf, [&](int i, int j) {
      const double alpha = 0.5 * kPi * j / nf;
      return on_circle(rho - rf * std::cos(alpha), 2 * kPi * i / m, zc - rf * std::sin(alpha));
    });
  }
  // Boss side and top.
  bld.begin_patch(ProxyType::Cylinder, rb, Cylinder{V::Zero(), V::UnitZ(), rb}, 1, radial_z,
                  cylinder_distance(V::Zero(), V::UnitZ(), rb));
  cylinder_side(bld, rb, t + rf, t + hb, m, nb);
  bld.begin_patch(ProxyType::Plane, 0, Plane{V(0, 0, t + hb), V(0, 0, 1)}, 1,
                  [](const V&) { return V(0, 0, 1); }, plane_distance(V(0, 0, t + hb), V(0, 0, 1)));
  disk(bld, rb, t + hb, m, segments(rb, res));

  const double area = 4 * w * w + 8 * w * t + (4 * w * w - kPi * rho * rho) +
                      2 * kPi * rf * (rho * kPi / 2 - rf) + 2 * kPi * rb * (hb - rf) + kPi * rb * rb;
  const double fillet_volume =
      2 * kPi * (rf * rf * (rb + rf / 2) - kPi * rf * rf * rho / 4 + rf * rf * rf / 3);
  const double volume = 4 * w * w * t + kPi * rb * rb * hb + fillet_volume;
  return bld.finish(area, volume);
}

void write_labelled(const LabelledMesh& shape, const std::string& dir) {
  const std::string base = dir.empty() || dir.back() == '/' ? dir + shape.name : dir + "/" + shape.name;
  write_off(base + ".off", shape.mesh);
  std::ofstream out(base + ".labels.txt");
  for (int p : shape.patch) out << p << '\n';
  if (!out) throw std::runtime_error("cannot write " + base + ".labels.txt");
}

}  // namespace hvsa::test
