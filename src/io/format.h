// The formats read_mesh knows, from the file extension, and reading a whole
// file into memory.
#pragma once
#include <string>

namespace hvsa::io {

enum class Format { off, obj, ply, stl };

/// "OFF", "OBJ", "PLY", "STL".
const char* format_name(Format format);

/// The format of `path` from its extension (case-insensitive).
/// \throw InputError "PATH: ..." for a missing or unknown extension.
Format format_of(const std::string& path);

/// The whole file. \throw InputError "PATH: cannot open file (...)" or
/// "PATH: cannot read file (...)".
std::string read_file(const std::string& path);

}  // namespace hvsa::io
