// Atomic file replacement for the library's own writers (write_colored_ply).
// The CLI has its own copy for its outputs (apps/hvsa/atomic_file.h).
#pragma once
#include <string>

namespace hvsa::io {

/// Writes `content` to a temporary file next to `path` and renames it, so that
/// an interrupted run never leaves half a file. A link to a regular file is
/// followed (the file is replaced, the link kept); an existing device, FIFO
/// or terminal (/dev/stdout, /dev/null) is written in place.
/// \throw InputError on failure, for a directory and for a dangling link.
void write_file_atomically(const std::string& path, const std::string& content);

}  // namespace hvsa::io
