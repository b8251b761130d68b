#include "support/cad_generator.h"

#include <cmath>
#include <random>
#include <stdexcept>

#include "support/cad_builder.h"
#include "support/cad_rings.h"

namespace hvsa::test {
using namespace cad;

namespace {

// Uniform in [lo, hi) from the generator's raw 64-bit output.
class Draw {
 public:
  explicit Draw(std::uint64_t seed) : engine_(seed * 0x9E3779B97F4A7C15ull + 0x2545F4914F6CDD1Dull) {}
  double operator()(double lo, double hi) {
    const double u = static_cast<double>(engine_() >> 11) * 0x1.0p-53;
    return lo + (hi - lo) * u;
  }

 private:
  std::mt19937_64 engine_;
};

}  // namespace

CadPartParameters cad_part_parameters(std::uint64_t seed) {
  Draw draw(seed);
  CadPartParameters p{};
  p.w = draw(0.9, 1.2);
  p.t = draw(0.25, 0.4);
  p.boss_radius = draw(0.4, 0.55) * p.w;
  p.fillet_radius = draw(0.08, 0.15);
  p.boss_height = draw(0.2, 0.4);  // of the cylinder above the fillet
  p.chamfer_deg = draw(20, 70);
  p.step_radius = p.boss_radius - draw(0.1, 0.15);
  p.step_height = draw(0.15, 0.3);
  p.dome_deg = draw(30, 75);
  p.hole_radius = draw(0.15, 0.3) * p.w;
  p.hole_chamfer_deg = draw(20, 70);
  // The chamfer at most half the plate deep, the bottom one a quarter.
  const double top_width = draw(0.08, 0.15);
  p.hole_chamfer_radius =
      p.hole_radius + std::min(top_width, 0.5 * p.t * std::tan(radians(p.hole_chamfer_deg)));
  p.bottom_chamfer = draw(0, 1) < 0.5;
  p.bottom_chamfer_deg = draw(20, 70);
  const double bottom_width = draw(0.05, 0.1);
  p.bottom_chamfer_radius =
      p.hole_radius + std::min(bottom_width, 0.25 * p.t * std::tan(radians(p.bottom_chamfer_deg)));
  p.res = draw(14, 20);
  p.stretch = draw(1, 2.5);
  return p;
}

LabelledMesh random_cad_part(std::uint64_t seed) {
  return cad_part(cad_part_parameters(seed), "part_" + std::to_string(seed));
}

LabelledMesh cad_part(const CadPartParameters& p, const std::string& name) {
  const double w = p.w, t = p.t, rb = p.boss_radius, rf = p.fillet_radius, r2 = p.step_radius;
  const double rho = rb + rf;  // the fillet's outer radius on the plate top
  const double alpha = radians(p.chamfer_deg), beta = radians(p.dome_deg);
  const double z1 = t + rf + p.boss_height;           // top of the boss cylinder
  const double z2 = z1 + (rb - r2) / std::tan(alpha);  // top of the chamfer
  const double z3 = z2 + p.step_height;                // the dome's rim
  const double Rs = r2 / std::sin(beta), zs = z3 - Rs * std::cos(beta);
  const double r = p.hole_radius, R = p.hole_chamfer_radius;
  const double gamma = radians(p.hole_chamfer_deg), depth = (R - r) / std::tan(gamma);
  const double Rb = p.bottom_chamfer ? p.bottom_chamfer_radius : r;
  const double gamma_b = radians(p.bottom_chamfer_deg);
  const double depth_b = p.bottom_chamfer ? (Rb - r) / std::tan(gamma_b) : 0.0;
  if (!(rho < 0.9 * w && r2 > 0 && R < 0.9 * w && Rb < 0.9 * w && depth + depth_b < t && p.stretch >= 1 &&
        p.chamfer_deg >= 1 && p.chamfer_deg <= 89))
    throw std::invalid_argument(name + ": bad dimensions");

  const double res = p.res, along = res / p.stretch;
  // Along a curved profile at most 15° per segment, as CAD tessellators bound
  // the angle: coarser, a fillet of two strips is two cones, not a torus.
  auto arc_res = [&](double radius, double angle) { return std::max(along, angle / radians(15) / (radius * angle)); };
  // Straight profiles at least two segments long: the three circles of one
  // segment of a bore and one of its chamfer lie on a torus, which eq. (1)
  // (distances at the corners) then measures as exact as the true pair.
  int n = segments(2 * w, res);
  n += n % 2;  // holed_rectangle starts at (centre.x + w, 0)
  const int nt = segments(t, along);
  const P2 boss(-w, 0), hole(w, 0);
  Builder b(name);
  // Plate bottom: a plain square under the boss, a holed one under the hole.
  b.begin_surface(axis_plane(2, -1, 0.0), 0, 1);
  grid(b, n, n, [&](int i, int j) { return V(lin(-2 * w, 0, i, n), lin(-w, w, j, n), 0.0); });
  holed_rectangle(b, hole, w, w, n, n, 0.0, Rb, res);
  b.begin_surface(axis_plane(2, 1, t), 0, 1);
  holed_rectangle(b, boss, w, w, n, n, t, rho, res);
  holed_rectangle(b, hole, w, w, n, n, t, R, res);
  box_sides(b, -2 * w, 2 * w, -w, w, 0, t, 2 * n, n, nt);

  // The boss: θ = −π/2 on the fillet's arc touches the cylinder, θ = −π the plate.
  b.begin_surface(Torus{V(boss.x(), boss.y(), t + rf), V::UnitZ(), rho, rf}, rf, -1);
  revolve(b, boss, arc(P2(rho, t + rf), rf, -kPi / 2, -kPi, P2(rb, t + rf), P2(rho, t), arc_res(rf, kPi / 2)), res);
  b.begin_surface(Cylinder{V(boss.x(), boss.y(), 0), V::UnitZ(), rb}, rb, 1);
  revolve(b, boss, line(P2(rb, t + rf), P2(rb, z1), along, 2), res);
  b.begin_surface(cone_through(boss, P2(r2, z2), P2(rb, z1)), 0, 1);
  revolve(b, boss, line(P2(rb, z1), P2(r2, z2), along, 2), res);
  b.begin_surface(Cylinder{V(boss.x(), boss.y(), 0), V::UnitZ(), r2}, r2, 1);
  revolve(b, boss, line(P2(r2, z2), P2(r2, z3), along, 2), res);
  b.begin_surface(Sphere{V(boss.x(), boss.y(), zs), Rs}, Rs, 1);
  revolve(b, boss, arc(P2(0, zs), Rs, 0, beta, P2(0, zs + Rs), P2(r2, z3), arc_res(Rs, beta)), res);

  // The hole, from the top face down.
  b.begin_surface(cone_through(hole, P2(r, t - depth), P2(R, t)), 0, -1);
  revolve(b, hole, line(P2(R, t), P2(r, t - depth), along, 2), res);
  b.begin_surface(Cylinder{V(hole.x(), hole.y(), 0), V::UnitZ(), r}, r, -1);
  revolve(b, hole, line(P2(r, t - depth), P2(r, depth_b), along, 2), res);
  if (p.bottom_chamfer) {
    b.begin_surface(cone_through(hole, P2(r, depth_b), P2(Rb, 0)), 0, -1);
    revolve(b, hole, line(P2(r, depth_b), P2(Rb, 0), along, 2), res);
  }

  // Fillet by Pappus, as cylinder_with_fillet (cad_parts.cpp).
  const double fillet_area = kPi * rf / 2 * 2 * kPi * (rho - 2 * rf / kPi);
  const double fillet_volume =
      kPi * (rho * rho - rb * rb) * rf - kPi * rf * rf / 4 * 2 * kPi * (rho - 4 * rf / (3 * kPi));
  const double H = Rs * (1 - std::cos(beta));  // the dome's height above its rim
  const double area = (8 * w * w - kPi * Rb * Rb) + (8 * w * w - kPi * (rho * rho + R * R)) + 12 * w * t +
                      fillet_area + 2 * kPi * rb * p.boss_height +
                      kPi * (rb + r2) * (rb - r2) / std::sin(alpha) + 2 * kPi * r2 * p.step_height +
                      2 * kPi * Rs * H + kPi * (r + R) * (R - r) / std::sin(gamma) +
                      2 * kPi * r * (t - depth - depth_b) +
                      (p.bottom_chamfer ? kPi * (r + Rb) * (Rb - r) / std::sin(gamma_b) : 0.0);
  const double hole_volume = frustum_volume(depth, r, R) + kPi * r * r * (t - depth - depth_b) +
                             frustum_volume(depth_b, r, Rb);
  const double boss_volume = fillet_volume + kPi * rb * rb * (z1 - t) + frustum_volume(z2 - z1, rb, r2) +
                             kPi * r2 * r2 * p.step_height + cap_volume(Rs, H);
  return b.finish(area, 8 * w * w * t - hole_volume + boss_volume);
}

}  // namespace hvsa::test
