// Generated test meshes with known answers.
#pragma once
#include <string>

#include "hvsa/mesh.h"

namespace hvsa::test {

/// Axis-aligned cube [0,1]^3 cut into n×n quads per side, two triangles each,
/// oriented outwards; `open_top` leaves out the z = 1 side.
Mesh cube(int n = 1, bool open_top = false);

/// A regular grid of n×n quads (2 triangles each) spanning the plane through
/// `origin` with spanning directions u and v (lengths = side lengths).
Mesh plane_grid(int n, const Eigen::Vector3d& origin, const Eigen::Vector3d& u,
                const Eigen::Vector3d& v);

/// Concatenation of two meshes (indices of b shifted).
Mesh concatenate(const Mesh& a, const Mesh& b);

/// The mesh moved by `offset`.
Mesh translated(Mesh m, const Eigen::Vector3d& offset);

/// Writes an ASCII OFF file (for the CLI tests).
void write_off(const std::string& path, const Mesh& m);

}  // namespace hvsa::test
