// The reader behind hvsa::read_mesh, on content already in memory: what
// read_mesh runs once it has read the file, and what the fuzzers call
// (fuzz/), so that both exercise the same code.
#pragma once
#include <functional>
#include <string>

#include "hvsa/mesh.h"
#include "io/format.h"

namespace hvsa::io {

/// Reads a mesh of `format` from `content`. `name` starts every message
/// ("NAME:LINE: problem"), as the path does for read_mesh.
/// \throw InputError as read_mesh does (hvsa/io.h).
Mesh read_mesh_from_memory(std::string content, const std::string& name, Format format,
                           const std::function<void(double)>& progress = {});

}  // namespace hvsa::io
