// Generated test meshes with known answers.
#pragma once
#include <array>
#include <string>
#include <vector>

#include "hvsa/mesh.h"
#include "hvsa/proxy.h"

namespace hvsa::test {

/// Axis-aligned cube [0,1]^3 cut into n×n quads per side, two triangles each,
/// oriented outwards; `open_top` leaves out the z = 1 side.
Mesh cube(int n = 1, bool open_top = false);

/// The closed surface of a union of unit cells (integer corners `cells`),
/// each exposed cell side cut into n×n quads, oriented outwards, welded.
/// Cells must not touch along an edge or corner only (the surface would not
/// be manifold there).
Mesh voxel_solid(const std::vector<std::array<int, 3>>& cells, int n);

/// A (2·holes + 1) × 3 × 1 slab of cells with `holes` square holes through
/// it: a closed surface of genus `holes`, Euler characteristic 2 − 2·holes.
Mesh slab_with_holes(int holes, int n);

/// A regular grid of n×n quads (2 triangles each) spanning the plane through
/// `origin` with spanning directions u and v (lengths = side lengths).
Mesh plane_grid(int n, const Eigen::Vector3d& origin, const Eigen::Vector3d& u,
                const Eigen::Vector3d& v);

/// Two triangles per cell of a (columns+1) × (rows+1) vertex grid stored
/// row by row from vertex `first`, oriented like (i,j) → (i+1,j) → (i+1,j+1).
void add_grid_triangles(Mesh& m, int first, int columns, int rows);

/// Sphere cap of polar angle theta_max around +z (rings × sectors quads,
/// a fan at the pole), vertices exactly on the sphere.
Mesh sphere_cap(const Eigen::Vector3d& center, double radius, double theta_max, int rings,
                int sectors);

/// Patch of the torus t: u in [u0, u1] (nu quads) around its axis, v in
/// [v0, v1] (nv quads) around the tube (v = 0 outermost); a full turn wraps.
/// Vertex (u, v): center + (R + r cos v)(cos u e1 + sin u e2) + r sin v axis,
/// moved by N(0, sigma²) along the normal when sigma > 0.
Mesh torus_patch(const Torus& t, double u0, double u1, int nu, double v0, double v1, int nv, double sigma = 0,
                 unsigned seed = 1);

/// Strip of the cylinder x² + y² = r² (axis z), angles [0, angle], z in
/// [0, length], vertices exactly on the cylinder.
Mesh cylinder_strip(double radius, double angle, double length, int around, int along);

/// Height field z = f(x, y) on [-h, h]², n × n quads.
template <class F>
Mesh height_field(int n, double h, F&& f) {
  Mesh m = plane_grid(n, Eigen::Vector3d(-h, -h, 0), Eigen::Vector3d(2 * h, 0, 0),
                      Eigen::Vector3d(0, 2 * h, 0));
  for (auto& p : m.positions) p.z() = f(p.x(), p.y());
  return m;
}

/// x ↦ scale·R·x + t for every vertex.
Mesh transformed(Mesh m, const Eigen::Matrix3d& R, double scale, const Eigen::Vector3d& t);

/// Every vertex moved by N(0, sigma²) in each coordinate, from `seed`.
Mesh with_noise(Mesh m, double sigma, unsigned seed);

/// Every vertex moved along its normal (the area-weighted mean of its
/// triangles' normals) by N(0, sigma²), from `seed`: the issue's "noise
/// along the normal".
Mesh with_normal_noise(Mesh m, double sigma, unsigned seed);

/// Concatenation of two meshes (indices of b shifted).
Mesh concatenate(const Mesh& a, const Mesh& b);

/// Edges not shared by exactly two triangles (0 for a closed manifold mesh).
int edges_not_shared_by_two(const Mesh& m);

/// The mesh moved by `offset`.
Mesh translated(Mesh m, const Eigen::Vector3d& offset);

/// Writes an ASCII OFF file (for the CLI tests).
void write_off(const std::string& path, const Mesh& m);

}  // namespace hvsa::test
