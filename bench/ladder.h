// The scale ladder of the remeshing benchmark: a mesh refined by flat
// midpoint subdivision (the surface stays exactly the same, only the number
// of triangles grows 4x a level), noisy copies, two-component copies, and a
// fast OFF writer for the results. No CGAL here.
#pragma once
#include <cstdint>
#include <string>

#include "hvsa/mesh.h"

namespace bench {

/// One level of flat midpoint subdivision: each triangle into 4, one new
/// vertex at the midpoint of every edge shared by all its triangles (also at
/// a non-manifold edge), vertex positions unchanged, orientation kept. A
/// triangle with a repeated vertex stays degenerate (the midpoint of a
/// zero-length edge is its vertex). source_face is dropped.
hvsa::Mesh subdivide_midpoint(const hvsa::Mesh& mesh);

/// `levels` levels (0: a copy without source_face).
hvsa::Mesh subdivide_midpoint(const hvsa::Mesh& mesh, int levels);

/// Every vertex moved by isotropic Gaussian noise of standard deviation
/// sigma_relative × the bounding-box diagonal per coordinate. Deterministic
/// for a seed on every platform (std::mt19937_64 and Box–Muller, not
/// std::normal_distribution, whose output the standard leaves open).
hvsa::Mesh add_gaussian_noise(const hvsa::Mesh& mesh, double sigma_relative = 1e-4,
                              std::uint64_t seed = 1);

/// The mesh and a copy translated along x beside it, gap_relative × its
/// x extent apart: two connected components.
hvsa::Mesh two_components(const hvsa::Mesh& mesh, double gap_relative = 0.25);

/// ASCII OFF, coordinates in shortest round-trip form; written through
/// bench::write_text_file. \throw std::runtime_error on failure.
void write_off(const std::string& path, const hvsa::Mesh& mesh);

}  // namespace bench
