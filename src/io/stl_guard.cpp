// STL guards. CGAL 5.5 reads a truncated ASCII STL shorter than 84 bytes as an
// empty file, knows only lower-case keywords (else it reads the text as
// binary), and welds points through a std::map where a NaN compares equal to
// anything; it reads the triangles a binary header announces and drops the
// rest silently. The binary records are checked before CGAL reads them, an
// ASCII STL is lower-cased, and after a failure a line scanner (ASCII) or a
// size check (binary) looks for a precise message.
#include <bit>
#include <cctype>
#include <cmath>
#include <cstdint>
#include <sstream>

#include "io/guard.h"

namespace hvsa::io {
namespace {

/// An ASCII STL, line by line: solid, then facets of three vertices.
/// (Keywords were lower-cased before CGAL read the file.)
std::optional<Problem> scan_stl_ascii(std::string_view text) {
  Lines lines(text);
  std::string_view line;
  bool in_loop = false, ended = false;
  int vertices = 0;
  while (lines.next(line)) {
    const auto tokens = split(line);
    if (tokens.empty()) continue;
    const std::string_view key = tokens[0];
    const std::size_t at = lines.number();
    if (ended) return Problem{at, "unexpected " + quote(key) + " after 'endsolid'"};
    if (key == "solid" || key == "endfacet") continue;
    if (key == "facet") {
      if (tokens.size() != 5 || tokens[1] != "normal")
        return Problem{at, "expected 'facet normal nx ny nz', got " + quote(join(tokens))};
      for (std::size_t k = 2; k < 5; ++k)
        if (parse_coordinate(tokens[k]) == Number::garbled)
          return Problem{at, "expected a number in the facet normal, got " + quote(tokens[k])};
    } else if (key == "outer") {
      if (tokens.size() != 2 || tokens[1] != "loop")
        return Problem{at, "expected 'outer loop', got " + quote(join(tokens))};
      in_loop = true;
      vertices = 0;
    } else if (key == "vertex") {
      if (!in_loop) return Problem{at, "'vertex' outside an 'outer loop'"};
      if (tokens.size() != 4)
        return Problem{at, "expected 3 coordinates after 'vertex', got " + quote(join(tokens, 1))};
      if (auto problem = check_coordinates(tokens, 1, 3, at)) return problem;
      ++vertices;
    } else if (key == "endloop") {
      if (vertices != 3)
        return Problem{at, "facet has " + std::to_string(vertices) + " vertices (an STL facet has 3)"};
      in_loop = false;
    } else if (key == "endsolid") {
      ended = true;
    } else {
      return Problem{at, "unexpected " + quote(key) +
                             " (expected facet, outer loop, vertex, endloop, endfacet or endsolid)"};
    }
  }
  if (!ended) return Problem{0, "ASCII STL has no 'endsolid' line (truncated)"};
  return std::nullopt;
}

}  // namespace

std::optional<Problem> diagnose_stl(std::string_view bytes) {
  const bool text = bytes.find('\0') == std::string_view::npos;
  if (text) {
    const std::size_t start = bytes.find_first_not_of(" \t\r\n\v\f");
    if (start != std::string_view::npos && bytes.substr(start, 5) == "solid") return scan_stl_ascii(bytes);
    return std::nullopt;
  }
  if (bytes.size() < 84)
    return Problem{0, "file is too short for a binary STL (" + std::to_string(bytes.size()) +
                          " bytes, the header alone takes 84)"};
  const std::uint64_t announced = read_le32(bytes, 80);
  if (bytes.size() < 84 + 50 * announced)
    return Problem{0, "binary STL header announces " + std::to_string(announced) +
                          " triangles but the file holds data for " +
                          std::to_string((bytes.size() - 84) / 50) + " (truncated)"};
  return std::nullopt;
}

/// CGAL's STL reader welds points through a std::map, where a NaN compares
/// equal to anything and may silently vanish into another point: the vertex
/// floats of a binary STL are checked before CGAL sees them.
std::optional<Problem> check_binary_stl_coordinates(std::string_view bytes) {
  if (bytes.size() < 84) return std::nullopt;
  const std::uint64_t count = read_le32(bytes, 80);
  if (bytes.size() < 84 + 50 * count) return std::nullopt;  // not binary, or truncated
  // More whole triangle records than the header announces: CGAL would read
  // the announced ones and drop the rest silently.
  const bool binary = bytes.find('\0') != std::string_view::npos;
  if (binary && (bytes.size() - 84) % 50 == 0 && bytes.size() >= 84 + 50 * (count + 1))
    return Problem{0, "binary STL header announces " + std::to_string(count) +
                          " triangles but the file holds data for " +
                          std::to_string((bytes.size() - 84) / 50)};
  if (binary && bytes.size() > 84 + 50 * count)
    return Problem{0, std::to_string(bytes.size() - 84 - 50 * count) + " bytes after the " +
                          std::to_string(count) + " triangles the binary STL header announces"};
  for (std::uint64_t t = 0; t < count; ++t) {
    for (std::size_t k = 3; k < 12; ++k) {  // the 3 normal floats come first
      const float value = std::bit_cast<float>(read_le32(bytes, 84 + 50 * t + 4 * k));
      if (!std::isfinite(value)) {
        std::ostringstream shown;
        shown << value;
        return Problem{
            0, "non-finite coordinate " + shown.str() + " in triangle " + std::to_string(t)};
      }
    }
  }
  return std::nullopt;
}

void prepare_stl(std::string& content) {
  if (content.find('\0') != std::string::npos) return;
  const std::size_t start = content.find_first_not_of(" \t\r\n\v\f");
  if (start != std::string::npos && content.size() - start >= 5) {
    std::string head = content.substr(start, 5);
    for (char& c : head) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
    if (head == "solid")
      for (char& c : content) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  }
}

}  // namespace hvsa::io
