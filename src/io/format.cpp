#include "io/format.h"

#include <algorithm>
#include <cctype>
#include <cerrno>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <system_error>

#include "io/guard.h"

namespace hvsa::io {

const char* format_name(Format format) {
  switch (format) {
    case Format::off:
      return "OFF";
    case Format::obj:
      return "OBJ";
    case Format::ply:
      return "PLY";
    case Format::stl:
      return "STL";
  }
  return "?";
}

Format format_of(const std::string& path) {
  std::string ext = std::filesystem::path(path).extension().string();
  std::transform(ext.begin(), ext.end(), ext.begin(),
                 [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
  if (ext == ".off") return Format::off;
  if (ext == ".obj") return Format::obj;
  if (ext == ".ply") return Format::ply;
  if (ext == ".stl") return Format::stl;
  if (ext.empty()) fail(path, "no file extension (expected .off, .obj, .ply or .stl)");
  fail(path, "unknown extension " + quote(std::filesystem::path(path).extension().string()) +
                 " (expected .off, .obj, .ply or .stl)");
}

std::string read_file(const std::string& path) {
  const auto cannot_open = [&](const std::string& why) {
    fail(path, "cannot open file (" + why + ")");
  };
  std::error_code ec;
  const auto status = std::filesystem::status(path, ec);
  if (status.type() == std::filesystem::file_type::not_found)
    cannot_open(std::make_error_code(std::errc::no_such_file_or_directory).message());
  if (ec) cannot_open(ec.message());
  if (std::filesystem::is_directory(status))
    cannot_open(std::make_error_code(std::errc::is_a_directory).message());
  if (!std::filesystem::is_regular_file(status)) cannot_open("not a regular file");

  errno = 0;
  std::ifstream in(path, std::ios::in | std::ios::binary);
  if (!in.is_open()) cannot_open(errno ? std::strerror(errno) : "unknown error");
  // In one read of the file's size (a stream buffer grown by doubling copied
  // a 70 MB file several times), then whatever follows if it grew meanwhile.
  std::string content;
  const std::uintmax_t size = std::filesystem::file_size(path, ec);
  if (!ec && size > 0) {
    content.resize(static_cast<std::size_t>(size));
    in.read(content.data(), static_cast<std::streamsize>(size));
    content.resize(static_cast<std::size_t>(in.gcount()));
  }
  if (!in.bad() && in.good()) {
    std::ostringstream rest;
    rest << in.rdbuf();
    content += std::move(rest).str();
  }
  if (in.bad()) fail(path, std::string("cannot read file (") + std::strerror(errno) + ")");
  return content;
}

}  // namespace hvsa::io
