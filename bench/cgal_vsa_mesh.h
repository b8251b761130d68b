// CGAL's planar VSA and its own coarse mesh (anchors + triangulation), as the
// reference remesher of the remeshing comparison. CGAL stays in the .cpp.
#pragma once
#include <string>

#include "hvsa/mesh.h"

namespace bench {

/// Runs CGAL's Variational_shape_approximation (L2,1, incremental seeding, k
/// proxies, run_to_convergence(0.1)) on the mesh file and returns its
/// extract_mesh() output with CGAL's defaults (subdivision ratio 5, relative
/// to the chord, dihedral-angle weighted, optimised anchors, PCA planes).
/// Empty when CGAL cannot read the file as a polygon mesh or yields no
/// triangles.
hvsa::Mesh cgal_vsa_mesh(const std::string& path, int k);

}  // namespace bench
