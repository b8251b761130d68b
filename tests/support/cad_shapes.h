// Closed CAD-like test meshes made of analytic patches, with the ground-truth
// patch of every face: planes, spheres, cylinders and a torus fillet (more
// parts, with cones and tori, in cad_parts.h).
//
// Every mesh is closed, watertight (seam vertices are welded, so each edge has
// exactly two faces), consistently oriented with outward normals, and its
// vertices lie on the analytic surfaces of their patches (up to rounding).
// Triangles are roughly uniform: every patch is sampled with about `res`
// segments per unit of length, and seams shared by two patches have the same
// samples on both sides.
#pragma once
#include <Eigen/Core>
#include <functional>
#include <string>
#include <vector>

#include "hvsa/mesh.h"
#include "hvsa/proxy.h"

namespace hvsa::test {

struct LabelledMesh {
  Mesh mesh;
  std::vector<int> patch;             ///< #F ground-truth patch id of each face
  std::vector<ProxyType> patch_type;  ///< per patch id: its analytic type
  std::string name;
  /// Per patch id: the true radius of a sphere, cylinder, torus (its minor
  /// radius, the ball of a rolling-ball fillet) or blend (the ball); 0 for
  /// planes and cones (a cone's half-angle is in patch_proxy).
  std::vector<double> patch_radius;
  /// Per patch id: the exact analytic surface the patch lies on, in mesh
  /// coordinates (unbounded: the patch is the part of it its faces cover).
  /// Its type is patch_type's.
  std::vector<Proxy> patch_proxy;
  /// Per patch id: +1 where the solid is on the negative side of patch_proxy
  /// (the surface's outward normal is normal_at(patch_proxy)), −1 where it is
  /// on the positive side (a hole's cylinder or cone, a concave fillet's torus).
  std::vector<int> patch_orientation;
  /// Per patch id: unsigned distance of a point to the patch's analytic surface.
  std::vector<std::function<double(const Eigen::Vector3d&)>> patch_distance;
  double exact_area = 0;    ///< area of the analytic surface
  double exact_volume = 0;  ///< volume of the analytic solid

  int num_patches() const { return static_cast<int>(patch_type.size()); }
};

/// Box of outer size a × b × c, centred at the origin, axis-aligned, with all
/// 12 edges rounded by radius r (r < min(a, b, c) / 2): 6 planes,
/// 12 quarter-cylinders and 8 sphere octants, 26 patches.
LabelledMesh rounded_box(double a, double b, double c, double r, double res = 22);

/// Cylinder of radius r around z, z in [-h/2, h/2], closed by two planar
/// disks: 1 cylinder + 2 planes.
LabelledMesh capped_cylinder(double r, double h, double res = 28);

/// Square plate [-w, w]² × [0, t] with a cylindrical boss of radius rb
/// standing on it up to z = t + hb, and a concave fillet of radius rf between
/// the boss side and the plate top (a ball of radius rf rolled around the
/// boss: its centre runs on the circle of radius rb + rf at height t + rf).
/// Patches: plate bottom, 4 plate sides, plate top (planes), fillet (a
/// rolling ball around a circle: the torus about z through (0, 0, t + rf) of
/// radii rb + rf and rf, orientation −1), boss side (cylinder), boss top
/// (plane): 9 patches. cylinder_with_fillet (cad_parts.h) is the same part
/// sampled in rings.
/// \pre rb + rf < w, rf < hb
LabelledMesh filleted_boss(double w = 1.0, double t = 0.3, double rb = 0.4, double hb = 0.6,
                           double rf = 0.15, double res = 20);

/// Cylinder of radius r around z, z in [-length/2, length/2] (length of the
/// cylindrical part), closed by two hemispheres of radius r: 1 cylinder +
/// 2 spheres. The hemispheres are tangent to the cylinder (normals agree at
/// the seams).
LabelledMesh ball_ended_rod(double r, double length, double res = 30);

/// Writes dir/<name>.off and dir/<name>.labels.txt (one patch id per face, in
/// face order).
void write_labelled(const LabelledMesh& shape, const std::string& dir);

}  // namespace hvsa::test
