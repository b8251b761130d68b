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

/// Writes `content` to a temporary file next to `path` and renames it, so that
/// an interrupted run never leaves half a file. A link to a regular file is
/// followed (the file is replaced, the link kept); an existing device, FIFO
/// or terminal (/dev/stdout, /dev/null) is written in place.
/// \throw InputError on failure, for a directory and for a dangling link.
void write_file_atomically(const std::string& path, const std::string& content);

}  // namespace hvsa
