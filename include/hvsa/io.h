// Mesh files in and out. Reading goes through CGAL 5.5 (OFF, OBJ, PLY ASCII
// and binary, STL ASCII and binary).
#pragma once
#include <array>
#include <cstdint>
#include <functional>
#include <string>
#include <vector>

#include "hvsa/mesh.h"

namespace hvsa {

/// Reads a mesh. Polygons are triangulated (Mesh::source_face keeps the input
/// face of each triangle), duplicate points are welded (STL soups) and faces
/// are oriented consistently where the surface allows it.
/// \throw InputError "PATH: problem" for a missing or unreadable file, an
/// unknown extension, garbled or truncated content, NaN/Inf coordinates, a face
/// index out of range or a file with no faces (with the line number where
/// the format has lines). `progress`, when given, is told the share done,
/// 0..1, after each stage (loading, parsing, welding, orienting,
/// triangulating): a mesh of 10^6 faces takes seconds.
Mesh read_mesh(const std::string& path, const std::function<void(double fraction)>& progress = {});

/// Orients the triangles consistently where the surface allows it, as
/// read_mesh does (the majority orientation of each part wins), keeping
/// their count, order and vertex indices: for a mesh built from arrays.
/// Returns whether any triangle was turned; a consistent mesh costs one sort
/// of its edges and is left as it is.
bool orient_consistently(Mesh& mesh);

/// A binary little-endian PLY with one RGB colour per triangle (gray where
/// face_colors has none), as bytes: any mesh, non-manifold as it is.
std::string colored_ply(const Mesh& mesh, const std::vector<std::array<std::uint8_t, 3>>& face_colors);

/// colored_ply written to a temporary file next to `path`, then renamed.
/// \throw InputError when it cannot be written.
void write_colored_ply(const std::string& path, const Mesh& mesh,
                       const std::vector<std::array<std::uint8_t, 3>>& face_colors);

}  // namespace hvsa
