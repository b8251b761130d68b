// What the reader harnesses (fuzz/read.cpp) and the regression test
// (tests/io_regression_test.cpp) share: how a fuzz input becomes file content
// for each reader, and what a valid result of the reader is.
//
// OFF, OBJ, PLY ASCII and STL ASCII take the input as the whole file (their
// seed corpora differ). The two binary harnesses frame the input, so that the
// fuzzer spends its time in the binary data rather than in the header text:
//   PLY binary: "ply\nformat binary_little_endian 1.0\n" (big endian when the
//     first byte is odd) + the input after its first byte (the rest of the
//     header, then the data);
//   STL binary: an 80-byte header without "solid", a triangle count (from the
//     input length when the first byte is even, else the next 4 bytes of the
//     input, little endian), then the rest of the input as records.
#pragma once
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <cstring>
#include <string>
#include <string_view>

#include "hvsa/mesh.h"
#include "io/format.h"

namespace hvsa::fuzz {

enum class Reader { off, obj, ply_ascii, ply_binary, stl_ascii, stl_binary };

struct ReaderInfo {
  Reader reader;
  const char* harness;  ///< fuzz_read_<harness>, fuzz/corpus/<harness>, fuzz/regressions/<harness>
  io::Format format;
  const char* name;     ///< the "path" in messages
};

inline constexpr ReaderInfo kReaders[] = {
    {Reader::off, "read_off", io::Format::off, "fuzz.off"},
    {Reader::obj, "read_obj", io::Format::obj, "fuzz.obj"},
    {Reader::ply_ascii, "read_ply_ascii", io::Format::ply, "fuzz.ply"},
    {Reader::ply_binary, "read_ply_binary", io::Format::ply, "fuzz.ply"},
    {Reader::stl_ascii, "read_stl_ascii", io::Format::stl, "fuzz.stl"},
    {Reader::stl_binary, "read_stl_binary", io::Format::stl, "fuzz.stl"},
};

inline const ReaderInfo& info(Reader reader) { return kReaders[static_cast<int>(reader)]; }

/// The file content a fuzz input stands for (see above).
inline std::string file_content(Reader reader, std::string_view input) {
  switch (reader) {
    case Reader::ply_binary: {
      const bool big = !input.empty() && (static_cast<unsigned char>(input[0]) & 1);
      std::string file = big ? "ply\nformat binary_big_endian 1.0\n"
                             : "ply\nformat binary_little_endian 1.0\n";
      if (!input.empty()) file.append(input.substr(1));
      return file;
    }
    case Reader::stl_binary: {
      std::string file(80, '\0');
      std::memcpy(file.data(), "binary STL from fuzz/reader_inputs.h", 36);
      std::uint32_t count = 0;
      std::string_view records = input.empty() ? input : input.substr(1);
      if (!input.empty() && (static_cast<unsigned char>(input[0]) & 1) && records.size() >= 4) {
        for (int k = 3; k >= 0; --k) count = (count << 8) | static_cast<unsigned char>(records[k]);
        records.remove_prefix(4);
      } else {
        count = static_cast<std::uint32_t>(records.size() / 50);
      }
      for (int k = 0; k < 4; ++k) file.push_back(static_cast<char>((count >> (8 * k)) & 0xff));
      file.append(records);
      return file;
    }
    default:
      return std::string(input);
  }
}

/// Empty when `mesh` is a valid result of read_mesh, else what is wrong:
/// at least one triangle, finite positions, indices in range, source faces in
/// range when present.
inline const char* mesh_problem(const Mesh& mesh) {
  if (mesh.triangles.empty()) return "no triangle";
  for (const auto& p : mesh.positions)
    if (!std::isfinite(p.x()) || !std::isfinite(p.y()) || !std::isfinite(p.z()))
      return "non-finite position";
  const auto nv = static_cast<long long>(mesh.positions.size());
  for (const auto& t : mesh.triangles)
    for (int i : t)
      if (i < 0 || i >= nv) return "index out of range";
  if (!mesh.source_face.empty()) {
    if (mesh.source_face.size() != mesh.triangles.size()) return "source_face size differs from #F";
    for (int s : mesh.source_face)
      if (s < 0 || static_cast<std::size_t>(s) >= mesh.num_input_faces()) return "source face out of range";
  } else if (mesh.input_face_count != 0 && mesh.input_face_count != mesh.triangles.size()) {
    return "input_face_count differs from #F without source_face";
  }
  return nullptr;
}

}  // namespace hvsa::fuzz
