#include "atomic_file.h"

#include <cerrno>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <unistd.h>

#include "hvsa/errors.h"

namespace hvsa::cli {

namespace {
// Devices, FIFOs and terminals (-o /dev/stdout, -o /dev/null) are written
// in place: a rename would replace them with a regular file.
void write_in_place(const std::string& path, const std::string& content) {
  std::ofstream out(path, std::ios::binary);
  if (!out) throw InputError(path + ": cannot write (" + std::strerror(errno) + ")");
  out.write(content.data(), static_cast<std::streamsize>(content.size()));
  out.flush();
  if (!out) throw InputError(path + ": write failed");
}
}  // namespace

void write_file_atomically(const std::string& given, const std::string& content) {
  namespace fs = std::filesystem;
  std::string path = given;
  std::error_code ec;
  if (fs::exists(fs::symlink_status(given, ec))) {
    const fs::file_status st = fs::status(given, ec);  // through links
    if (!fs::exists(st)) throw InputError(given + ": is a symbolic link to nothing");
    if (fs::is_directory(st)) throw InputError(given + ": is a directory");
    if (!fs::is_regular_file(st)) return write_in_place(given, content);
    // A link to a regular file: the file is replaced, the link kept.
    if (fs::is_symlink(fs::symlink_status(given, ec))) {
      const fs::path target = fs::canonical(given, ec);
      if (ec) throw InputError(given + ": cannot resolve the link (" + ec.message() + ")");
      path = target.string();
    }
  }
  // Same directory as the target, so that the rename is atomic.
  const std::string tmp = path + ".tmp." + std::to_string(::getpid());
  {
    std::ofstream out(tmp, std::ios::binary | std::ios::trunc);
    if (!out) throw InputError(given + ": cannot write file (" + std::strerror(errno) + ")");
    out.write(content.data(), static_cast<std::streamsize>(content.size()));
    out.flush();
    if (!out) {
      std::remove(tmp.c_str());
      throw InputError(given + ": write failed (disk full?)");
    }
  }
  fs::rename(tmp, path, ec);
  if (ec) {
    std::remove(tmp.c_str());
    throw InputError(given + ": cannot rename temporary file (" + ec.message() + ")");
  }
}

}  // namespace hvsa::cli
