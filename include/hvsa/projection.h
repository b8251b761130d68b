// Approximation by vertex projection (paper §4): every vertex is moved onto
// the proxies of the regions it belongs to.
#pragma once
#include "hvsa/approximate.h"
#include "hvsa/mesh.h"

namespace hvsa {

/// The mesh with each vertex replaced by the average of its projections onto
/// the proxy of every distinct region among its triangles (one projection for
/// a vertex inside a region, two or more on region boundaries). Faces,
/// source_face and vertex order are kept. A vertex in no triangle stays where
/// it is. \throw InputError when result.labels does not match the mesh.
Mesh project_vertices(const Mesh& mesh, const Result& result);

}  // namespace hvsa
