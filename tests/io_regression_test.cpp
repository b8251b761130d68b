// Inputs the fuzzers found (fuzz/regressions/<harness>/, docs/fuzzing.md),
// replayed through the reader behind read_mesh: each one must give a valid
// mesh or an hvsa::InputError. Plus what each fix promises, spelled out.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <iterator>
#include <sstream>
#include <string>

#include "hvsa/errors.h"
#include "io/read_mesh.h"
#include "reader_inputs.h"

namespace {

namespace fs = std::filesystem;
using hvsa::io::Format;

std::string slurp(const fs::path& path) {
  std::ifstream in(path, std::ios::binary);
  return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

std::string message_of(const std::string& content, Format format) {
  try {
    hvsa::io::read_mesh_from_memory(content, "in", format);
  } catch (const hvsa::InputError& e) {
    return e.what();
  }
  return "no error";
}

TEST(FuzzRegression, EveryInputGivesAMeshOrAnInputError) {
  int replayed = 0;
  for (const hvsa::fuzz::ReaderInfo& reader : hvsa::fuzz::kReaders) {
    const fs::path dir = fs::path(HVSA_FUZZ_REGRESSIONS) / reader.harness;
    if (!fs::is_directory(dir)) continue;
    for (const auto& entry : fs::directory_iterator(dir)) {
      SCOPED_TRACE(entry.path().string());
      const std::string content = hvsa::fuzz::file_content(reader.reader, slurp(entry.path()));
      try {
        const hvsa::Mesh mesh = hvsa::io::read_mesh_from_memory(content, reader.name, reader.format);
        const char* problem = hvsa::fuzz::mesh_problem(mesh);
        EXPECT_EQ(problem, nullptr) << problem;
      } catch (const hvsa::InputError&) {
      } catch (const std::exception& e) {
        ADD_FAILURE() << "not an InputError: " << e.what();
      }
      ++replayed;
    }
  }
  EXPECT_GT(replayed, 0) << "no regression input under " << HVSA_FUZZ_REGRESSIONS;
}

TEST(FuzzRegression, OffColoursOutOfRangeAreIgnored) {
  // CGAL converted 655 to unsigned char (undefined): the colours are now
  // hidden from CGAL, the geometry reads as before.
  const std::string coff = "COFF\n3 1 0\n0 0 0 255 0 0 255\n1 0 0 0 655 0 255\n0 1 0 0 0 -9 255\n3 0 1 2 -4\n";
  const hvsa::Mesh mesh = hvsa::io::read_mesh_from_memory(coff, "in.off", Format::off);
  ASSERT_EQ(mesh.triangles.size(), 1u);
  ASSERT_EQ(mesh.positions.size(), 3u);
  EXPECT_EQ(mesh.positions[1], Eigen::Vector3d(1, 0, 0));
  const hvsa::Mesh st = hvsa::io::read_mesh_from_memory(
      "STCOFF\n3 1 0\n0 0 0 1e9 0 0 0.5 0.5\n1 0 0 1 1 1 0 0\n0 1 0 1 1 1 0 1\n3 0 1 2\n", "in.off", Format::off);
  EXPECT_EQ(st.triangles.size(), 1u);
}

TEST(FuzzRegression, OffCountsBeyondTheFileAreAParseError) {
  // Binary OFF header with 2^30 vertices: CGAL estimated a halfedge count
  // beyond int (undefined); negative counts likewise.
  std::string binary = "OFF BINARY\n";
  for (const unsigned char b : {0x40, 0, 0, 0, 0, 0, 0, 1, 0, 0, 0, 0}) binary.push_back(static_cast<char>(b));
  binary.append(64, '\0');
  EXPECT_EQ(message_of(binary, Format::off), "in: cannot parse OFF content (truncated or garbled file)");
  binary[11] = static_cast<char>(0xff);  // negative vertex count
  EXPECT_EQ(message_of(binary, Format::off), "in: cannot parse OFF content (truncated or garbled file)");
  // No newline after BINARY: nothing to read, no read past the buffer.
  EXPECT_EQ(message_of("OFF BINARY\r\x01\x02", Format::off),
            "in: cannot parse OFF content (truncated or garbled file)");
}

TEST(FuzzRegression, NOffFaceSizesOutOfRangeAreAParseError) {
  // CGAL cast the face size, read as a double, to std::size_t (undefined).
  EXPECT_EQ(message_of("nOFF\n3\n3 1 0\n0 0 0\n1 0 0\n0 1 0\n1e40 0 1 2\n", Format::off),
            "in: cannot parse OFF content (truncated or garbled file)");
  EXPECT_EQ(message_of("nOFF\n3\n3 1 0\n0 0 0\n1 0 0\n0 1 0\n-3 0 1 2\n", Format::off),
            "in: cannot parse OFF content (truncated or garbled file)");
}

}  // namespace
