#include "support/cad_parts.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <vector>

#include "support/cad_builder.h"

namespace hvsa::test {
namespace {

using namespace cad;
using P2 = Eigen::Vector2d;  // (ρ, z) in a profile, (x, y) in a plane

double radians(double degrees) { return degrees * kPi / 180; }

// i-th of n + 1 evenly spaced values from lo to hi, the ends and the middle
// exact: seams computed by two patches, and the start of a holed face's
// boundary (its angle must be 0), agree.
double lin(double lo, double hi, int i, int n) {
  if (i == 0) return lo;
  if (i == n) return hi;
  if (2 * i == n) return (lo + hi) / 2;
  return lo + (hi - lo) * i / n;
}

// Samples of a circle of radius rho (one on the axis).
int ring_count(double rho, double res) {
  return rho > 0 ? std::max(6, static_cast<int>(std::lround(2 * kPi * rho * res))) : 1;
}

V ring_point(const P2& centre, double rho, double phi, double z) {
  return V(centre.x() + rho * std::cos(phi), centre.y() + rho * std::sin(phi), z);
}

double angle_of(const P2& d) {
  const double a = std::atan2(d.y(), d.x());
  return a < 0 ? a + 2 * kPi : a;
}

// n + 1 samples of the profile segment p → q, n from its length; ends exact.
std::vector<P2> line(const P2& p, const P2& q, double res) {
  const int n = segments((q - p).norm(), res);
  std::vector<P2> out;
  for (int k = 0; k <= n; ++k) out.emplace_back(lin(p.x(), q.x(), k, n), lin(p.y(), q.y(), k, n));
  return out;
}

// Samples of the profile arc centre + radius·(sin θ, cos θ) for θ from a0
// to a1, its ends given (a seam's or a pole's exact values).
std::vector<P2> arc(const P2& centre, double radius, double a0, double a1, const P2& start,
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
void revolve(Builder& b, const P2& centre, const std::vector<P2>& profile, double res) {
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
void holed_rectangle(Builder& b, const P2& centre, double hx, double hy, int nx, int ny, double z,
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

Plane axis_plane(int axis, double sign, double at) {
  V normal = V::Zero(), point = V::Zero();
  normal[axis] = sign;
  point[axis] = at;
  return Plane{point, normal};
}

// The four vertical sides of the box [x0, x1] × [y0, y1] × [z0, z1]: x0, x1,
// y0, y1, with nx, ny, nz segments along x, y, z.
void box_sides(Builder& b, double x0, double x1, double y0, double y1, double z0, double z1, int nx,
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
Cone cone_through(const P2& centre, const P2& narrow, const P2& wide) {
  const double dz = wide.y() - narrow.y(), dr = wide.x() - narrow.x();
  const double sign = dz > 0 ? 1 : -1;
  const double half_angle = std::atan2(dr, std::abs(dz));
  const double apex_z = narrow.y() - sign * narrow.x() / std::tan(half_angle);
  return Cone{V(centre.x(), centre.y(), apex_z), V(0, 0, sign), half_angle};
}

double frustum_volume(double h, double r0, double r1) { return kPi * h * (r0 * r0 + r0 * r1 + r1 * r1) / 3; }
double cap_volume(double R, double H) { return kPi * H * H * (3 * R - H) / 3; }

}  // namespace

LabelledMesh chamfered_box(double chamfer_deg, double a, double b, double c, double r, double depth,
                           double res) {
  const double alpha = radians(chamfer_deg);
  const double R = r + depth * std::tan(alpha);  // the chamfer's radius at the faces
  if (!(chamfer_deg > 0 && chamfer_deg < 90 && r > 0 && depth > 0 && 2 * depth < c &&
        R < std::min(a, b) / 2))
    throw std::invalid_argument("chamfered_box: bad dimensions");
  const int nx = segments(a, res);
  int ny = segments(b, res);
  ny += ny % 2;  // holed_rectangle starts at (a/2, 0)
  const int nz = segments(c, res);
  const double zc = c / 2 - depth;  // where the chamfers meet the bore
  const P2 axis(0, 0);
  Builder bld("chamfered_box");
  box_sides(bld, -a / 2, a / 2, -b / 2, b / 2, -c / 2, c / 2, nx, ny, nz);
  for (int s = 0; s < 2; ++s) {
    const double z = s ? c / 2 : -c / 2;
    bld.begin_surface(axis_plane(2, s ? 1 : -1, z), 0, 1);
    holed_rectangle(bld, axis, a / 2, b / 2, nx, ny, z, R, res);
  }
  bld.begin_surface(cone_through(axis, P2(r, zc), P2(R, c / 2)), 0, -1);
  revolve(bld, axis, line(P2(R, c / 2), P2(r, zc), res), res);
  bld.begin_surface(Cylinder{V::Zero(), V::UnitZ(), r}, r, -1);
  revolve(bld, axis, line(P2(r, zc), P2(r, -zc), res), res);
  bld.begin_surface(cone_through(axis, P2(r, -zc), P2(R, -c / 2)), 0, -1);
  revolve(bld, axis, line(P2(r, -zc), P2(R, -c / 2), res), res);

  const double slant = depth / std::cos(alpha);
  const double area = 2 * a * b - 2 * kPi * R * R + 2 * c * (a + b) + 2 * kPi * r * (c - 2 * depth) +
                      2 * kPi * (r + R) * slant;
  const double volume = a * b * c - kPi * r * r * (c - 2 * depth) - 2 * frustum_volume(depth, r, R);
  return bld.finish(area, volume);
}

LabelledMesh countersunk_plate(double full_angle_deg, int holes, double w, double t, double r, double R,
                               double res) {
  const double alpha = radians(full_angle_deg / 2);
  const double sink = (R - r) / std::tan(alpha);  // depth of the countersink
  if (!(holes == 1 || holes == 2) || !(full_angle_deg > 0 && full_angle_deg < 180) ||
      !(r > 0 && r < R && R < w && sink < t))
    throw std::invalid_argument("countersunk_plate: bad dimensions");
  int n = segments(2 * w, res);
  n += n % 2;  // each hole's square is n × n, holed_rectangle starts at (cx + w, 0)
  const int nt = segments(t, res);
  const double W = holes * w;
  std::vector<P2> centres;
  for (int h = 0; h < holes; ++h) centres.emplace_back(holes == 1 ? 0.0 : (h ? w : -w), 0.0);
  Builder bld("countersunk_plate");
  // Bottom and top, one square of side 2w around each hole.
  for (int s = 0; s < 2; ++s) {
    bld.begin_surface(axis_plane(2, s ? 1 : -1, s ? t : 0.0), 0, 1);
    for (const P2& c : centres) holed_rectangle(bld, c, w, w, n, n, s ? t : 0.0, s ? R : r, res);
  }
  box_sides(bld, -W, W, -w, w, 0, t, holes * n, n, nt);
  for (const P2& c : centres) {
    bld.begin_surface(cone_through(c, P2(r, t - sink), P2(R, t)), 0, -1);
    revolve(bld, c, line(P2(R, t), P2(r, t - sink), res), res);
    bld.begin_surface(Cylinder{V(c.x(), c.y(), 0), V::UnitZ(), r}, r, -1);
    revolve(bld, c, line(P2(r, t - sink), P2(r, 0), res), res);
  }

  const double slant = sink / std::cos(alpha);
  const double per_hole_area = -kPi * (R * R + r * r) + 2 * kPi * r * (t - sink) + kPi * (r + R) * slant;
  const double area = 8 * W * w + 4 * t * (W + w) + holes * per_hole_area;
  const double volume = 4 * W * w * t - holes * (kPi * r * r * (t - sink) + frustum_volume(sink, r, R));
  return bld.finish(area, volume);
}

LabelledMesh cylinder_with_fillet(double w, double t, double rb, double hb, double rf, double res,
                                  double stretch) {
  if (!(rb > 0 && rf > 0 && rb + rf < w && rf < hb && t > 0 && stretch > 0))
    throw std::invalid_argument("cylinder_with_fillet: bad dimensions");
  int n = segments(2 * w, res);
  n += n % 2;  // holed_rectangle starts at (w, 0)
  const int nt = segments(t, res);
  const double rho = rb + rf, zc = t + rf;  // the fillet's major radius and centre height
  const double along = res / stretch;       // sampling along the profiles
  const P2 axis(0, 0);
  Builder bld("cylinder_with_fillet");
  bld.begin_surface(axis_plane(2, -1, 0), 0, 1);
  grid(bld, n, n, [&](int i, int j) { return V(lin(-w, w, i, n), lin(-w, w, j, n), 0); });
  box_sides(bld, -w, w, -w, w, 0, t, n, n, nt);
  bld.begin_surface(axis_plane(2, 1, t), 0, 1);
  holed_rectangle(bld, axis, w, w, n, n, t, rho, res);
  // θ = −π/2 touches the cylinder, θ = −π the plate top; the solid is
  // outside the tube.
  bld.begin_surface(Torus{V(0, 0, zc), V::UnitZ(), rho, rf}, rf, -1);
  revolve(bld, axis, arc(P2(rho, zc), rf, -kPi / 2, -kPi, P2(rb, zc), P2(rho, t), along), res);
  bld.begin_surface(Cylinder{V::Zero(), V::UnitZ(), rb}, rb, 1);
  revolve(bld, axis, line(P2(rb, zc), P2(rb, t + hb), along), res);
  bld.begin_surface(axis_plane(2, 1, t + hb), 0, 1);
  revolve(bld, axis, line(P2(rb, t + hb), P2(0, t + hb), res), res);

  // Fillet by Pappus: the annulus rb..rho × rf less the quarter disk of the
  // tube (centroid 4rf/3π inside its centre); its arc (centroid 2rf/π inside).
  const double fillet_volume =
      kPi * (rho * rho - rb * rb) * rf - kPi * rf * rf / 4 * 2 * kPi * (rho - 4 * rf / (3 * kPi));
  const double fillet_area = kPi * rf / 2 * 2 * kPi * (rho - 2 * rf / kPi);
  const double area = 4 * w * w + 8 * w * t + (4 * w * w - kPi * rho * rho) + fillet_area +
                      2 * kPi * rb * (hb - rf) + kPi * rb * rb;
  const double volume = 4 * w * w * t + kPi * rb * rb * hb + fillet_volume;
  return bld.finish(area, volume);
}

LabelledMesh cone_frustum_with_caps(double half_angle_deg, double r_bottom, double height, double res,
                                    double stretch) {
  const double alpha = radians(half_angle_deg);
  const double sn = std::sin(alpha), cs = std::cos(alpha), tn = std::tan(alpha);
  const double r_top = r_bottom - height * tn;
  if (!(alpha >= kMinConeHalfAngle && alpha <= kMaxConeHalfAngle && height > 0 && r_top > 0 &&
        stretch > 0))
    throw std::invalid_argument("cone_frustum_with_caps: bad dimensions");
  // Cap spheres: centre on the axis along the cone's normal from the rim.
  const double R_top = r_top / cs, z_top = height - r_top * tn;
  const double R_bot = r_bottom / cs, z_bot = -r_bottom * tn;
  const double rim = kPi / 2 - alpha;  // polar angle of both rims on their spheres
  const double along = res / stretch;
  const P2 axis(0, 0);
  Builder bld("cone_frustum_with_caps");
  bld.begin_surface(Cone{V(0, 0, r_bottom / tn), -V::UnitZ(), alpha}, 0, 1);
  revolve(bld, axis, line(P2(r_top, height), P2(r_bottom, 0), along), res);
  bld.begin_surface(Sphere{V(0, 0, z_top), R_top}, R_top, 1);
  revolve(bld, axis, arc(P2(0, z_top), R_top, 0, rim, P2(0, z_top + R_top), P2(r_top, height), along), res);
  bld.begin_surface(Sphere{V(0, 0, z_bot), R_bot}, R_bot, 1);
  revolve(bld, axis, arc(P2(0, z_bot), R_bot, rim, kPi, P2(r_bottom, 0), P2(0, z_bot - R_bot), along), res);

  // Cap heights beyond the rim planes: the top one R(1 − sin α), the bottom
  // one, past its sphere's equator, R(1 + sin α).
  const double H_top = R_top * (1 - sn), H_bot = R_bot * (1 + sn);
  const double area = kPi * (r_bottom + r_top) * height / cs + 2 * kPi * (R_top * H_top + R_bot * H_bot);
  const double volume =
      frustum_volume(height, r_bottom, r_top) + cap_volume(R_top, H_top) + cap_volume(R_bot, H_bot);
  return bld.finish(area, volume);
}

}  // namespace hvsa::test
