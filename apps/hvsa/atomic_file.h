// Writing the CLI's output files (-o PATH, --outdir files) atomically.
#pragma once
#include <string>

namespace hvsa::cli {

/// Writes `content` to a temporary file next to `path` and renames it, so that
/// an interrupted run never leaves half a file. A link to a regular file is
/// followed (the file is replaced, the link kept); an existing device, FIFO
/// or terminal (/dev/stdout, /dev/null) is written in place.
/// \throw InputError on failure, for a directory and for a dangling link.
void write_file_atomically(const std::string& path, const std::string& content);

}  // namespace hvsa::cli
