// More closed CAD-like test meshes with ground truth (LabelledMesh, see
// cad_shapes.h for the guarantees every shape keeps): chamfers and
// countersinks (cones), a torus fillet and a tapered rod with tangent
// spherical caps. Every part is a solid of revolution about z, or a box or
// plate with such holes. Angles are in degrees.
//
// The surfaces of revolution are sampled in rings: a circle of radius ρ has
// max(6, round(2πρ·res)) samples (one on the axis), so that two patches
// meeting on a circle sample it identically. `stretch` > 1 (where offered)
// spaces the rings `stretch` times farther apart along the profile than the
// samples around them: anisotropic triangles of aspect ratio about
// `stretch`, long along the profile (the axis of a cylinder or cone).
// Plane patches are always isotropic.
#pragma once
#include "support/cad_shapes.h"

namespace hvsa::test {

/// Box [−a/2, a/2] × [−b/2, b/2] × [−c/2, c/2] with a cylindrical hole of
/// radius r along z whose top and bottom rims are chamfered, `depth` deep
/// along z. The chamfer angle is the cone's half-angle: the angle between
/// the chamfer's conical surface and the hole's axis (30°, 45°, 60°); the
/// chamfer widens the hole to r + depth·tan(angle) at the box faces.
/// Patches: x = −a/2, x = a/2, y = −b/2, y = b/2, z = −c/2, z = c/2 (planes;
/// the last two have the hole), top chamfer (cone, axis +z), hole (cylinder),
/// bottom chamfer (cone, axis −z): 9 patches, genus 1. The hole's cylinder
/// and cones have patch_orientation −1.
/// \pre 0 < chamfer_deg < 90, 2·depth < c, r + depth·tan < min(a, b)/2
LabelledMesh chamfered_box(double chamfer_deg = 45, double a = 2.0, double b = 1.6, double c = 1.0,
                           double r = 0.25, double depth = 0.15, double res = 20);

/// Plate [−holes·w, holes·w] × [−w, w] × [0, t] with `holes` (1 or 2)
/// countersunk holes, centred at (0, 0) or (±w, 0): a cone of full angle
/// `full_angle_deg` (82° or 90°: half-angle 41° or 45°) from radius R on
/// the top face down to the cylindrical hole of radius r through the plate.
/// Patches: bottom z = 0, top z = t, x = −holes·w, x = holes·w, y = −w,
/// y = w (planes), then per hole its countersink (cone, axis +z, apex
/// below) and its bore (cylinder): 6 + 2·holes patches, genus `holes`. The
/// cones and cylinders have patch_orientation −1.
/// \pre 0 < r < R < w, (R − r) / tan(full_angle/2) < t
LabelledMesh countersunk_plate(double full_angle_deg = 90, int holes = 2, double w = 1.0,
                               double t = 0.4, double r = 0.2, double R = 0.4, double res = 20);

/// filleted_boss's part (cad_shapes.h; same parameters) sampled in rings,
/// with `stretch`: square plate [−w, w]² × [0, t], cylinder of radius rb up
/// to z = t + hb, and the concave quarter torus of minor radius rf about z
/// (centre (0, 0, t + rf), major radius rb + rf) tangent to the plate top
/// and the cylinder. Patches: plate bottom, x = −w, x = w, y = −w, y = w,
/// plate top (planes), fillet (torus, orientation −1), cylinder side,
/// cylinder top (plane): 9 patches. Sampled in rings (not as
/// filleted_boss), `stretch` along the fillet's and cylinder's profile.
/// \pre rb + rf < w, rf < hb
LabelledMesh cylinder_with_fillet(double w = 1.0, double t = 0.3, double rb = 0.4, double hb = 0.6,
                                  double rf = 0.15, double res = 20, double stretch = 1);

/// Cone frustum about z narrowing upwards at `half_angle_deg`, radius
/// r_bottom at z = 0 and r_top = r_bottom − height·tan(half_angle) at
/// z = height, closed by the spherical caps tangent to the cone along the
/// rim circles (normals agree at the seams). A sphere tangent to the cone
/// along the circle of radius ρ at height z has its centre on the axis,
/// where the cone's normal line through the circle meets it: radius
/// ρ / cos(half_angle), centre z − ρ·tan(half_angle). So the top cap is less
/// than a hemisphere and the bottom one more. Patches: cone (apex on the
/// axis above, axis −z), top cap, bottom cap (spheres): 3 patches.
/// \pre 1° ≤ half_angle_deg ≤ 89°, r_top > 0
LabelledMesh cone_frustum_with_caps(double half_angle_deg = 20, double r_bottom = 0.6,
                                    double height = 1.0, double res = 24, double stretch = 1);

}  // namespace hvsa::test
