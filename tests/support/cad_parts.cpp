#include "support/cad_parts.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <vector>

#include "support/cad_builder.h"
#include "support/cad_rings.h"

namespace hvsa::test {
using namespace cad;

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
