// Mesh files in and out. Reading goes through CGAL 5.5 (OFF, OBJ, PLY ASCII
// and binary, STL ASCII and binary).
#pragma once
#include <array>
#include <cstdint>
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
/// the format has lines).
Mesh read_mesh(const std::string& path);

/// Writes a binary little-endian PLY with one RGB colour per triangle.
/// Writes to a temporary file next to `path` and renames it.
void write_colored_ply(const std::string& path, const Mesh& mesh,
                       const std::vector<std::array<std::uint8_t, 3>>& face_colors);

}  // namespace hvsa
