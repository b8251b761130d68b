// read_mesh: CGAL 5.5 parses the file into a polygon soup; this file adds what
// CGAL leaves out (checks, messages with line numbers, crash guards) and turns
// the soup into a hvsa::Mesh (weld, orient, triangulate).
//
// Pipeline:
//   1. extension -> format, whole file read into memory;
//   2. cheap guards on the happy path, where CGAL would crash, hang, allocate
//      what a garbled file announces, or lose data: the PLY header (and its
//      32-bit list lengths), the OFF counts, the floats of a binary STL; OBJ
//      text is adapted (tabs, "l" lines) to what CGAL's reader takes;
//   3. CGAL reads the soup from an in-memory stream;
//   4. our own checks: finite coordinates, indices in range, >= 3 vertices per
//      polygon, at least one polygon;
//   5. only when 3. or 4. failed: a small line scanner (ASCII OFF and OBJ) or a
//      size check (STL) looks for a precise message;
//   6. weld identical points, orient consistently, triangulate polygons.
//
// What CGAL 5.5 accepts silently and we therefore check ourselves: OFF faces
// with 0..2 vertices and OFF files with no face; OBJ face index n+1 (off by one
// in its range check) and index 0; OBJ "f 1 2 abc" (read as a 2-gon); PLY
// indices out of range; PLY vertex element without x, y or z (reads 0); PLY
// properties of an unknown type (silently dropped, so the data are misread);
// truncated ASCII STL shorter than 84 bytes (reads as an empty file); NaN in a
// binary STL (its point map may merge the NaN point into another one).
// What makes CGAL crash, hang or overflow with assertions off (release builds)
// and is guarded here: PLY "property" before any "element", PLY x/y/z of an
// integer type, PLY halfedge source/target not of type uint, PLY element
// counts beyond the file size, PLY 32-bit list lengths beyond the file size;
// OFF vertex/face counts, polygon sizes and edge counts beyond the file size
// (CGAL resizes its arrays to them up front, and doubles the edge count in an
// int). With assertions on, CGAL throws instead, which read_mesh also catches.
#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/IO/OBJ.h>
#include <CGAL/IO/OFF.h>
#include <CGAL/IO/PLY.h>
#include <CGAL/IO/STL.h>
#include <CGAL/Polygon_mesh_processing/orient_polygon_soup.h>
#include <CGAL/Polygon_mesh_processing/repair_polygon_soup.h>
#include <CGAL/Polygon_mesh_processing/triangulate_hole.h>

#include <algorithm>
#include <bit>
#include <cctype>
#include <cerrno>
#include <charconv>
#include <cmath>
#include <cstdint>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <limits>
#include <new>
#include <optional>
#include <sstream>
#include <string>
#include <string_view>
#include <system_error>
#include <tuple>
#include <utility>
#include <vector>

#include "hvsa/errors.h"
#include "hvsa/io.h"

namespace hvsa {
namespace {

namespace PMP = CGAL::Polygon_mesh_processing;
using Point = CGAL::Exact_predicates_inexact_constructions_kernel::Point_3;

/// The longest polygon the file being read can hold (a polygon of n vertices
/// takes at least 2n bytes). CGAL's OFF reader resizes a polygon to the vertex
/// count written in the file before it reads the indices: capping the
/// allocation turns a face line "99999999999 0 1 2" into a parse error instead
/// of a huge allocation.
thread_local std::size_t polygon_size_limit = std::numeric_limits<std::size_t>::max();

template <class T>
struct PolygonAllocator {
  using value_type = T;
  PolygonAllocator() = default;
  template <class U>
  PolygonAllocator(const PolygonAllocator<U>&) noexcept {}
  T* allocate(std::size_t n) {
    if (n > polygon_size_limit) throw std::length_error("polygon longer than the file");
    return std::allocator<T>().allocate(n);
  }
  void deallocate(T* p, std::size_t n) noexcept { std::allocator<T>().deallocate(p, n); }
  friend bool operator==(const PolygonAllocator&, const PolygonAllocator&) { return true; }
};

using Polygon = std::vector<std::size_t, PolygonAllocator<std::size_t>>;

struct Soup {
  std::vector<Point> points;
  std::vector<Polygon> polygons;
};

enum class Format { off, obj, ply, stl };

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

/// A problem found in a file; line 0 means "no line to point at".
struct Problem {
  std::size_t line = 0;
  std::string text;
};

[[noreturn]] void fail(const std::string& path, const Problem& problem) {
  std::string message = path;
  if (problem.line > 0) message += ":" + std::to_string(problem.line);
  message += ": " + problem.text;
  throw InputError(message);
}

[[noreturn]] void fail(const std::string& path, const std::string& text) {
  fail(path, Problem{0, text});
}

// ---------------------------------------------------------------------------
// Small text helpers shared by the scanners.

/// Iterates over the lines of a text, numbering them from 1.
class Lines {
 public:
  explicit Lines(std::string_view text) : text_(text) {}
  bool next(std::string_view& line) {
    if (pos_ >= text_.size()) return false;
    const std::size_t end = std::min(text_.find('\n', pos_), text_.size());
    line = text_.substr(pos_, end - pos_);
    pos_ = end + 1;
    ++number_;
    return true;
  }
  std::size_t number() const { return number_; }
  std::size_t offset() const { return std::min(pos_, text_.size()); }

 private:
  std::string_view text_;
  std::size_t pos_ = 0;
  std::size_t number_ = 0;
};

bool is_blank(char c) {
  return c == ' ' || c == '\t' || c == '\r' || c == '\v' || c == '\f' || c == '\n';
}

/// Tokens of a line into `tokens` (reused: scanning a file allocates once).
void split_into(std::string_view line, std::vector<std::string_view>& tokens) {
  tokens.clear();
  std::size_t i = 0;
  while (i < line.size()) {
    while (i < line.size() && is_blank(line[i])) ++i;
    const std::size_t start = i;
    while (i < line.size() && !is_blank(line[i])) ++i;
    if (i > start) tokens.push_back(line.substr(start, i - start));
  }
}

std::vector<std::string_view> split(std::string_view line) {
  std::vector<std::string_view> tokens;
  split_into(line, tokens);
  return tokens;
}

std::string_view strip_comment(std::string_view line) {
  return line.substr(0, std::min(line.find('#'), line.size()));
}

/// Quotes a token or a line for a message, shortened so the message stays readable.
std::string quote(std::string_view text) {
  std::string shown(text.substr(0, 40));
  if (text.size() > 40) shown += "...";
  for (char& c : shown)
    if (!std::isprint(static_cast<unsigned char>(c))) c = '?';
  return "'" + shown + "'";
}

std::string join(const std::vector<std::string_view>& tokens, std::size_t first = 0) {
  std::string joined;
  for (std::size_t i = first; i < tokens.size(); ++i) {
    if (!joined.empty()) joined += ' ';
    joined += tokens[i];
  }
  return joined;
}

enum class Number { ok, garbled, non_finite };

Number parse_coordinate(std::string_view token) {
  {  // the common case without a copy; strtod below takes what from_chars does not ("+1", hex)
    double value = 0;
    const auto [ptr, ec] = std::from_chars(token.data(), token.data() + token.size(), value);
    if (ec == std::errc() && ptr == token.data() + token.size() && !token.empty())
      return std::isfinite(value) ? Number::ok : Number::non_finite;
  }
  const std::string copy(token);
  char* end = nullptr;
  const double value = std::strtod(copy.c_str(), &end);
  if (copy.empty() || end != copy.c_str() + copy.size()) return Number::garbled;
  return std::isfinite(value) ? Number::ok : Number::non_finite;
}

bool parse_integer(std::string_view token, long long& value) {
  if (!token.empty() && token.front() == '+') token.remove_prefix(1);
  const auto [ptr, ec] = std::from_chars(token.data(), token.data() + token.size(), value);
  return !token.empty() && ec == std::errc() && ptr == token.data() + token.size();
}

/// Checks the first `count` tokens of a vertex line, starting at `first`.
std::optional<Problem> check_coordinates(const std::vector<std::string_view>& tokens,
                                         std::size_t first, std::size_t count, std::size_t line) {
  for (std::size_t k = first; k < first + count; ++k) {
    if (k >= tokens.size())
      return Problem{line, "expected " + std::to_string(count) + " coordinates, got " +
                               quote(join(tokens, first))};
    switch (parse_coordinate(tokens[k])) {
      case Number::ok:
        break;
      case Number::garbled:
        return Problem{
            line, "expected " + std::to_string(count) + " coordinates, got " + quote(tokens[k])};
      case Number::non_finite:
        return Problem{line, "non-finite coordinate " + quote(tokens[k])};
    }
  }
  return std::nullopt;
}

// ---------------------------------------------------------------------------
// Diagnostic scanners, run only after CGAL or our checks failed. They follow
// CGAL's reading closely enough to point at the offending line; when they find
// nothing, the caller falls back to a generic message.

/// CGAL doubles the edge count of an OFF header in an int: larger counts overflow.
constexpr long long max_off_edges = 1LL << 29;

/// Whether the edge count of an OFF header (ASCII or binary) is one CGAL can
/// take without a signed overflow. Reads the header the way CGAL does (stream
/// extraction, so "12-5" is two numbers); true when there is no count to
/// read, as CGAL then fails by itself.
bool off_edge_count_is_sane(std::string_view text) {
  std::istringstream in(std::string(text.substr(0, std::min<std::size_t>(text.size(), 1 << 16))));
  const auto skip_comments = [&in](char& c) {
    while ((in >> c) && c == '#') in.ignore(std::numeric_limits<std::streamsize>::max(), '\n');
    return static_cast<bool>(in);
  };
  char c = 0;
  if (!skip_comments(c)) return true;
  std::string keyword(1, c);
  while (in.get(c) && std::isalnum(static_cast<unsigned char>(c))) keyword += c;
  const int before_edges = keyword.find('n') != std::string::npos ? 3 : 2;
  if (!skip_comments(c)) return true;
  long long edges = 0;
  if (std::isdigit(static_cast<unsigned char>(c))) {
    in.putback(c);
    int count = 0;
    for (int k = 0; k < before_edges; ++k)
      if (!(in >> count)) return true;
    if (!(in >> edges)) return true;
  } else {  // "BINARY": big-endian int32 counts after the end of the line
    if (c != '\n') in.ignore(std::numeric_limits<std::streamsize>::max(), '\n');
    if (!in) return true;
    const std::size_t at = static_cast<std::size_t>(in.tellg()) + 4 * before_edges;
    if (at + 4 > text.size()) return true;
    std::uint32_t word = 0;
    for (std::size_t k = 0; k < 4; ++k)
      word = (word << 8) | static_cast<unsigned char>(text[at + k]);
    edges = static_cast<std::int32_t>(word);
  }
  return edges >= -max_off_edges && edges <= max_off_edges;
}

std::optional<Problem> scan_off(std::string_view text) {
  Lines lines(text);
  std::string_view line;
  std::vector<std::string_view> tokens;
  const auto next_tokens = [&] {
    while (lines.next(line)) {
      split_into(strip_comment(line), tokens);
      if (!tokens.empty()) return true;
    }
    return false;
  };

  if (!next_tokens()) return Problem{0, "file has no OFF header"};
  const std::string_view keyword = tokens[0];
  const std::size_t prefix = keyword.size() >= 3 ? keyword.size() - 3 : 0;
  if (keyword.size() < 3 || keyword.substr(prefix) != "OFF" ||
      keyword.substr(0, prefix).find_first_not_of("STCN4n") != std::string_view::npos)
    return Problem{lines.number(), "expected an OFF header, got " + quote(keyword)};
  if (tokens.size() > 1 && tokens[1] == "BINARY") return std::nullopt;  // no lines to point at
  if (keyword.substr(0, prefix).find('n') != std::string_view::npos) return std::nullopt;  // nOFF: CGAL's own checks
  const bool homogeneous = keyword.substr(0, prefix).find('4') != std::string_view::npos;

  std::size_t first = 1;
  if (tokens.size() == 1) {
    if (!next_tokens()) return Problem{0, "file ends after the OFF header (truncated)"};
    first = 0;
  }
  const std::size_t counts_line = lines.number();
  if (tokens.size() - first < 3)
    return Problem{counts_line,
                   "expected 3 counts (vertices faces edges), got " + quote(join(tokens, first))};
  long long nv = 0, nf = 0, ne = 0;
  if (!parse_integer(tokens[first], nv) || nv < 0)
    return Problem{counts_line, "bad vertex count " + quote(tokens[first])};
  if (!parse_integer(tokens[first + 1], nf) || nf < 0)
    return Problem{counts_line, "bad face count " + quote(tokens[first + 1])};
  if (!parse_integer(tokens[first + 2], ne) || ne < -max_off_edges || ne > max_off_edges)
    return Problem{counts_line, "bad edge count " + quote(tokens[first + 2])};
  if (tokens.size() - first > 3)  // CGAL starts the first vertex right after the counts
    return Problem{counts_line, "unexpected " + quote(tokens[first + 3]) + " after the counts"};

  const std::size_t needed = homogeneous ? 4 : 3;
  for (long long v = 0; v < nv; ++v) {
    if (!next_tokens())
      return Problem{0, "file ends after " + std::to_string(v) + " of " + std::to_string(nv) +
                            " vertices (truncated)"};
    if (auto problem = check_coordinates(tokens, 0, needed, lines.number())) return problem;
    if (homogeneous && std::strtod(std::string(tokens[3]).c_str(), nullptr) == 0.0)
      return Problem{lines.number(), "homogeneous coordinate w is 0"};
  }
  for (long long f = 0; f < nf; ++f) {
    if (!next_tokens())
      return Problem{0, "file ends after " + std::to_string(f) + " of " + std::to_string(nf) +
                            " faces (truncated)"};
    const std::size_t at = lines.number();
    long long n = 0;
    if (!parse_integer(tokens[0], n) || n < 0)
      return Problem{at, "expected a vertex count, got " + quote(tokens[0])};
    if (n < 3)
      return Problem{at,
                     "face " + std::to_string(f) + " has only " + std::to_string(n) + " vertices"};
    if (static_cast<long long>(tokens.size()) - 1 < n)
      return Problem{at, "face " + std::to_string(f) + " lists " +
                             std::to_string(tokens.size() - 1) + " of " + std::to_string(n) +
                             " vertex indices"};
    for (long long k = 1; k <= n; ++k) {
      long long index = 0;
      if (!parse_integer(tokens[k], index))
        return Problem{at, "expected a vertex index, got " + quote(tokens[k])};
      if (index < 0 || index >= nv)
        return Problem{at, "face index " + std::to_string(index) + " out of range (file has " +
                               std::to_string(nv) + " vertices)"};
    }
  }
  // CGAL stops at the declared count and would drop the rest silently.
  if (next_tokens())
    return Problem{lines.number(), "unexpected " + quote(join(tokens)) + " after the " +
                                       std::to_string(nf) + " faces the header declares"};
  return std::nullopt;
}

/// The statements CGAL's OBJ reader accepts (and ignores, except v and f).
bool is_known_obj_statement(std::string_view s) {
  static const char* const known[] = {
      "v",        "vt",       "vn",     "f",     "vp",       "bevel",    "lod",        "ctech",
      "c_interp", "usemap",   "usemtl", "stech", "d_interp", "mtllib",   "shadow_obj", "trace_obj",
      "o",        "g",        "s",      "p",     "cstype",   "deg",      "step",       "bmat",
      "con",      "curv",     "curv2",  "surf",  "parm",     "trim",     "hole",       "scrv",
      "sp",       "end",      "surf_1", "q0_1",  "q1_1",     "curv2d_1", "surf_2",     "q0_2",
      "q1_2",     "curv2d_2", "bsp",    "bzp",   "cdc",      "cdp",      "res"};
  return std::find(std::begin(known), std::end(known), s) != std::end(known);
}

std::optional<Problem> scan_obj(std::string_view text) {
  std::string_view line;
  std::size_t total_vertices = 0;
  for (Lines lines(text); lines.next(line);) {
    const auto tokens = split(strip_comment(line));
    if (!tokens.empty() && tokens[0] == "v") ++total_vertices;
  }
  const std::string total = std::to_string(total_vertices);

  std::size_t vertices = 0, faces = 0;
  for (Lines lines(text); lines.next(line);) {
    const auto tokens = split(strip_comment(line));
    if (tokens.empty()) continue;
    const std::size_t at = lines.number();
    if (tokens[0] == "v") {
      if (auto problem = check_coordinates(tokens, 1, 3, at)) return problem;
      ++vertices;
    } else if (tokens[0] == "f") {
      std::size_t corners = 0;
      for (std::size_t k = 1; k < tokens.size(); ++k) {
        const std::string_view token = tokens[k];
        long long index = 0;
        if (!parse_integer(token.substr(0, std::min(token.find('/'), token.size())), index))
          return Problem{at, "expected a vertex index, got " + quote(token)};
        if (index == 0 || index > static_cast<long long>(total_vertices))
          return Problem{at, "face index " + std::to_string(index) + " out of range (file has " +
                                 total + " vertices)"};
        if (index < 0 && -index > static_cast<long long>(vertices))
          return Problem{at, "face index " + std::to_string(index) + " out of range (" +
                                 std::to_string(vertices) + " vertices before this line)"};
        ++corners;
      }
      if (corners < 3)
        return Problem{at, "face " + std::to_string(faces) + " has only " +
                               std::to_string(corners) + " vertices"};
      ++faces;
    } else if (!is_known_obj_statement(tokens[0])) {
      return Problem{at, "unsupported OBJ statement " + quote(tokens[0])};
    }
  }
  if (faces == 0) return Problem{0, "mesh has no faces"};
  return std::nullopt;
}

std::uint32_t read_le32(std::string_view bytes, std::size_t at) {
  std::uint32_t value = 0;
  for (int i = 3; i >= 0; --i)
    value = (value << 8) | static_cast<unsigned char>(bytes[at + static_cast<std::size_t>(i)]);
  return value;
}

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

std::optional<Problem> diagnose(Format format, std::string_view content) {
  switch (format) {
    case Format::off:
      return scan_off(content);
    case Format::obj:
      return scan_obj(content);
    case Format::stl:
      return diagnose_stl(content);
    case Format::ply:
      return std::nullopt;  // the header was checked up front
  }
  return std::nullopt;
}

// ---------------------------------------------------------------------------
// PLY header guard (always run: it reads the header only).

struct PlyProperty {
  std::string name, type;  // type of a scalar, or index type of a list
  bool list = false;
  std::string size_type;  // of a list
  std::size_t line = 0;
};

struct PlyElement {
  std::string name;
  std::size_t count = 0;
  std::size_t line = 0;
  std::vector<PlyProperty> properties;
  const PlyProperty* find(std::string_view property) const {
    for (const PlyProperty& p : properties)
      if (p.name == property) return &p;
    return nullptr;
  }
};

bool is_ply_integer_type(std::string_view t) {
  for (const char* name : {"char", "int8", "uchar", "uint8", "short", "int16", "ushort", "uint16",
                           "int", "int32", "uint", "uint32"})
    if (t == name) return true;
  return false;
}

bool is_ply_float_type(std::string_view t) {
  return t == "float" || t == "float32" || t == "double" || t == "float64";
}

std::size_t ply_type_size(std::string_view t) {
  if (t == "char" || t == "int8" || t == "uchar" || t == "uint8") return 1;
  if (t == "short" || t == "int16" || t == "ushort" || t == "uint16") return 2;
  if (t == "double" || t == "float64") return 8;
  return 4;
}

/// Walks the data of a PLY file through its lists, without storing anything,
/// and reports a list longer than what follows it in the file.
std::optional<Problem> check_ply_data(std::string_view bytes, std::size_t pos,
                                              const std::vector<PlyElement>& elements, bool ascii,
                                              bool big_endian) {
  std::size_t line = 1 + static_cast<std::size_t>(std::count(
                             bytes.begin(), bytes.begin() + static_cast<long>(pos), '\n'));
  const std::string past_the_end = "runs past the end of the file (truncated or garbled file)";
  const auto truncated = [&](const PlyElement& e, std::size_t item) {
    return Problem{0,
                   "PLY data ends inside " + e.name + " " + std::to_string(item) + " (truncated)"};
  };
  // ASCII: the next whitespace-separated token, counting lines.
  const auto next_token = [&](std::string_view& token) {
    while (pos < bytes.size() && is_blank(bytes[pos])) line += bytes[pos++] == '\n';
    const std::size_t start = pos;
    while (pos < bytes.size() && !is_blank(bytes[pos])) ++pos;
    token = bytes.substr(start, pos - start);
    return !token.empty();
  };
  // ASCII: a value of the property's type (CGAL's reader fails on the file
  // without saying where); coordinates finite.
  const PlyElement* element = nullptr;
  std::size_t item = 0;
  const auto check_value = [&](std::string_view token, const PlyProperty& p) -> std::optional<Problem> {
    const std::string where = element->name + " " + std::to_string(item) + " property '" + p.name + "'";
    if (is_ply_float_type(p.type)) {
      const Number n = parse_coordinate(token);
      if (n == Number::garbled) return Problem{line, "expected a number for " + where + ", got " + quote(token)};
      const bool coordinate = (element->name == "vertex" || element->name == "vertices") &&
                              (p.name == "x" || p.name == "y" || p.name == "z");
      if (n == Number::non_finite && coordinate)
        return Problem{line, "non-finite coordinate " + quote(token) + " in " + element->name + " " +
                                 std::to_string(item)};
      // strtof rounds as a float reader does: 3.4028235e38 is FLT_MAX, 1e39 is inf.
      if (n == Number::ok && (p.type == "float" || p.type == "float32") &&
          !std::isfinite(std::strtof(std::string(token).c_str(), nullptr)))
        return Problem{line, "value " + quote(token) + " of " + where + " does not fit its type float"};
      return std::nullopt;
    }
    long long value = 0;
    if (!parse_integer(token, value))
      return Problem{line, "expected an integer (" + p.type + ") for " + where + ", got " + quote(token)};
    return std::nullopt;
  };
  for (const PlyElement& e : elements) {
    element = &e;
    for (item = 0; item < e.count; ++item) {
      for (const PlyProperty& p : e.properties) {
        std::string_view token;
        if (ascii) {
          if (!next_token(token)) return truncated(e, item);
          if (!p.list) {
            if (auto problem = check_value(token, p)) return problem;
            continue;
          }
          long long length = 0;
          if (!parse_integer(token, length) || length < 0 ||
              static_cast<unsigned long long>(length) > (bytes.size() - pos) / 2)
            return Problem{line, "PLY list length " + quote(token) + " in " + e.name + " " +
                                     std::to_string(item) + " " + past_the_end};
          for (long long k = 0; k < length; ++k) {
            if (!next_token(token)) return truncated(e, item);
            if (auto problem = check_value(token, p)) return problem;
          }
          continue;
        }
        if (!p.list) {
          pos += ply_type_size(p.type);
          if (pos > bytes.size()) return truncated(e, item);
          continue;
        }
        const std::size_t width = ply_type_size(p.size_type);
        if (pos + width > bytes.size()) return truncated(e, item);
        std::uint64_t length = 0;
        for (std::size_t k = 0; k < width; ++k) {
          const auto byte =
              static_cast<unsigned char>(bytes[pos + (big_endian ? k : width - 1 - k)]);
          length = (length << 8) | byte;
        }
        const bool negative = p.size_type[0] != 'u' && (length >> (8 * width - 1)) != 0;
        pos += width;
        if (negative || length > (bytes.size() - pos) / ply_type_size(p.type))
          return Problem{0, "PLY list length " +
                                (negative ? std::string("< 0") : std::to_string(length)) + " in " +
                                e.name + " " + std::to_string(item) + " " + past_the_end};
        pos += length * ply_type_size(p.type);
      }
    }
  }
  // CGAL reads the declared items and would drop the rest silently (the
  // header's counts too small); trailing white space is harmless.
  if (ascii) {
    std::string_view token;
    if (next_token(token))
      return Problem{line, "unexpected " + quote(token) + " after the last item the PLY header declares"};
  } else if (bytes.find_first_not_of(" \t\r\n", pos) != std::string_view::npos) {
    return Problem{0, std::to_string(bytes.size() - pos) +
                          " bytes after the last item the PLY header declares"};
  }
  return std::nullopt;
}

std::optional<Problem> check_ply_header(std::string_view bytes) {
  Lines lines(bytes);
  std::string_view line;
  if (!lines.next(line) || split(line).size() != 1 || split(line)[0] != "ply")
    return Problem{1, "not a PLY file (the first line is not 'ply')"};
  if (!lines.next(line)) return Problem{0, "PLY header has no format line (truncated)"};
  bool ascii = false, big_endian = false;
  {
    const auto tokens = split(line);
    if (tokens.size() != 3 || tokens[0] != "format")
      return Problem{2, "garbled PLY header line " + quote(line) + " (expected the format)"};
    ascii = tokens[1] == "ascii";
    big_endian = tokens[1] == "binary_big_endian";
    if (tokens[1] != "ascii" && tokens[1] != "binary_little_endian" &&
        tokens[1] != "binary_big_endian")
      return Problem{2, "unknown PLY format " + quote(tokens[1]) +
                            " (expected ascii, binary_little_endian or binary_big_endian)"};
  }

  std::vector<PlyElement> elements;
  std::size_t data_start = 0;
  for (;;) {
    if (!lines.next(line))
      return Problem{0, "PLY header has no end_header line (truncated or garbled file)"};
    const auto tokens = split(line);
    const std::size_t at = lines.number();
    const Problem garbled{at, "garbled PLY header line " + quote(line)};
    if (tokens.empty()) return garbled;
    if (tokens[0] == "comment" || tokens[0] == "obj_info") continue;
    if (tokens[0] == "end_header") {
      if (tokens.size() != 1) return garbled;
      data_start = lines.offset();
      break;
    }
    if (tokens[0] == "element") {
      long long count = 0;
      if (tokens.size() != 3 || !parse_integer(tokens[2], count) || count < 0) return garbled;
      elements.push_back({std::string(tokens[1]), static_cast<std::size_t>(count), at, {}});
    } else if (tokens[0] == "property") {
      if (elements.empty()) return garbled;
      PlyProperty property;
      property.line = at;
      if (tokens.size() >= 2 && tokens[1] == "list") {
        if (tokens.size() != 5) return garbled;
        if (!is_ply_integer_type(tokens[2]))
          return Problem{at, "unsupported PLY list size type " + quote(tokens[2])};
        if (!is_ply_integer_type(tokens[3]) && !is_ply_float_type(tokens[3]))
          return Problem{at, "unknown PLY property type " + quote(tokens[3])};
        property.list = true;
        property.size_type = tokens[2];
        property.type = tokens[3];
        property.name = tokens[4];
      } else {
        if (tokens.size() != 3) return garbled;
        if (!is_ply_integer_type(tokens[1]) && !is_ply_float_type(tokens[1]))
          return Problem{at, "unknown PLY property type " + quote(tokens[1])};
        property.type = tokens[1];
        property.name = tokens[2];
      }
      elements.back().properties.push_back(property);
    } else {
      return garbled;
    }
  }

  // Every item takes at least one byte: a larger count cannot be honest, and
  // CGAL would loop over it (forever for an element without properties).
  const std::size_t remaining = bytes.size() - data_start;
  for (const PlyElement& e : elements)
    if (e.count > remaining)
      return Problem{e.line, "PLY header announces " + std::to_string(e.count) + " " + e.name +
                                 " items but only " + std::to_string(remaining) +
                                 " bytes of data follow (truncated)"};

  bool has_vertices = false;
  for (const PlyElement& e : elements) {
    if (e.name == "vertex" || e.name == "vertices") {
      has_vertices = true;
      for (const char* axis : {"x", "y", "z"}) {
        const PlyProperty* p = e.find(axis);
        if (!p) return Problem{e.line, "PLY " + e.name + " element has no property '" + axis + "'"};
        if (p->list || !is_ply_float_type(p->type))
          return Problem{p->line, "PLY vertex property '" + p->name + "' has type " +
                                      (p->list ? "list" : p->type) + " (expected float or double)"};
      }
    } else if (e.name == "face" || e.name == "faces") {
      const PlyProperty* p = e.find("vertex_indices");
      if (!p) p = e.find("vertex_index");
      if (!p) return Problem{e.line, "PLY " + e.name + " element has no vertex_indices property"};
      if (!p->list ||
          (p->type != "int" && p->type != "int32" && p->type != "uint" && p->type != "uint32"))
        return Problem{p->line, "PLY face property '" + p->name +
                                    "' must be a list of int or uint (got " +
                                    (p->list ? "list of " + p->type : p->type) + ")"};
    } else if (e.name == "halfedge") {
      for (const char* end : {"source", "target"}) {
        const PlyProperty* p = e.find(end);
        if (p && (p->list || (p->type != "uint" && p->type != "uint32")))
          return Problem{p->line, "unsupported PLY halfedge property '" + p->name + "' of type " +
                                      p->type + " (expected uint)"};
      }
    }
  }
  if (!has_vertices) return Problem{0, "PLY file has no vertex element"};

  // Walk the data before CGAL reads it: CGAL resizes a list to the length
  // written in the file (32-bit lengths could ask for gigabytes) and ignores
  // what follows the declared items.
  return check_ply_data(bytes, data_start, elements, ascii, big_endian);
}

// ---------------------------------------------------------------------------
// Reading with CGAL.

/// OBJ text as CGAL's reader can take it: tabs become spaces (CGAL skips to
/// the next ' ' after each face index, so "f\t1\t2\t3" would read as a 1-gon)
/// and polyline statements "l" become comments (CGAL rejects them). The length
/// and the line numbering are unchanged.
void prepare_obj(std::string& text) {
  std::replace(text.begin(), text.end(), '\t', ' ');
  std::size_t start = 0;
  while (start < text.size()) {
    const std::size_t first = text.find_first_not_of(" \r\v\f", start);
    if (first != std::string::npos && text[first] == 'l' &&
        (first + 1 == text.size() || is_blank(text[first + 1])))
      text[first] = '#';
    const std::size_t end = text.find('\n', start);
    if (end == std::string::npos) break;
    start = end + 1;
  }
}

bool off_header_is_plausible(std::istream& in, std::size_t size) {
  const CGAL::File_scanner_OFF header(in);
  if (!in) return false;
  // Each vertex takes at least 5 bytes ("0 0 0" or 12 in binary), each face at
  // least 2 ("0\n"); CGAL resizes its arrays to the announced counts up front.
  const std::size_t nv = header.size_of_vertices(), nf = header.size_of_facets();
  return nv <= size && nf <= size && 5 * nv + 2 * nf <= size + 1;
}

/// Runs the CGAL reader on `content`, which it borrows (moved into the stream
/// and back, so it is never copied).
bool read_soup(Format format, std::string& content, Soup& soup) {
  const std::size_t size = content.size();
  if (format == Format::off && !off_edge_count_is_sane(content)) return false;
  struct LimitPolygons {
    explicit LimitPolygons(std::size_t limit) { polygon_size_limit = limit; }
    ~LimitPolygons() { polygon_size_limit = std::numeric_limits<std::size_t>::max(); }
  } limit(size / 2 + 3);
  std::istringstream in(std::move(content), std::ios::in | std::ios::binary);
  bool ok = false;
  try {
    const auto np = CGAL::parameters::verbose(false);
    switch (format) {
      case Format::off:
        ok = off_header_is_plausible(in, size);
        if (ok) {
          in.clear();
          in.seekg(0);
          ok = CGAL::IO::read_OFF(in, soup.points, soup.polygons, np);
        }
        break;
      case Format::obj:
        ok = CGAL::IO::read_OBJ(in, soup.points, soup.polygons, np);
        break;
      case Format::ply:
        ok = CGAL::IO::read_PLY(in, soup.points, soup.polygons, np);
        break;
      case Format::stl:
        ok = CGAL::IO::read_STL(in, soup.points, soup.polygons, np);
        break;
    }
  } catch (const std::bad_alloc&) {
    content = std::move(in).str();
    throw;
  } catch (const std::exception&) {  // CGAL::Failure_exception, std::length_error, ...
    ok = false;
  }
  content = std::move(in).str();
  return ok;
}

std::string format_index(std::size_t index) {
  // Negative indices of a PLY file arrive wrapped around.
  if (index > static_cast<std::size_t>(std::numeric_limits<long long>::max()))
    return std::to_string(static_cast<long long>(index));
  return std::to_string(index);
}

/// Our own checks of what CGAL returned.
std::optional<Problem> check_soup(const Soup& soup, Format format) {
  for (std::size_t v = 0; v < soup.points.size(); ++v) {
    const Point& p = soup.points[v];
    for (int axis = 0; axis < 3; ++axis) {
      if (std::isfinite(p[axis])) continue;
      std::ostringstream value;
      value << p[axis];
      std::string where = "vertex " + std::to_string(v);
      if (format == Format::stl) {  // STL has no vertex list: name the triangle
        for (std::size_t f = 0; f < soup.polygons.size(); ++f)
          if (std::count(soup.polygons[f].begin(), soup.polygons[f].end(), v)) {
            where = "triangle " + std::to_string(f);
            break;
          }
      }
      return Problem{0, "non-finite coordinate " + value.str() + " in " + where};
    }
  }
  for (std::size_t f = 0; f < soup.polygons.size(); ++f) {
    const Polygon& polygon = soup.polygons[f];
    for (std::size_t index : polygon)
      if (index >= soup.points.size())
        return Problem{0, "face index " + format_index(index) + " out of range in face " +
                              std::to_string(f) + " (file has " +
                              std::to_string(soup.points.size()) + " vertices)"};
    if (polygon.size() < 3)
      return Problem{0, "face " + std::to_string(f) + " has only " +
                            std::to_string(polygon.size()) + " vertices"};
  }
  if (soup.polygons.empty()) return Problem{0, "mesh has no faces"};
  return std::nullopt;
}

// ---------------------------------------------------------------------------
// Orientation.

struct OrientationLog {
  std::vector<char> reversed;                               // per polygon of the oriented soup
  std::vector<std::pair<std::size_t, std::size_t>> copies;  // (vertex, its copy)
};

struct OrientationVisitor : PMP::Default_orientation_visitor {
  OrientationLog* log = nullptr;
  void polygon_orientation_reversed(std::size_t polygon) {
    if (log) log->reversed[polygon] ^= 1;
  }
  void duplicated_vertex(std::size_t vertex, std::size_t copy) {
    if (log) log->copies.emplace_back(vertex, copy);
  }
};

std::size_t find_root(std::vector<std::size_t>& parent, std::size_t i) {
  while (parent[i] != i) i = parent[i] = parent[parent[i]];
  return i;
}

/// Orients the polygons consistently where the surface allows it, keeping
/// polygon count, order and vertex indices.
/// - Polygons with a repeated vertex index (degenerate, possibly only after
///   welding) are left out of CGAL's orientation and kept as they are.
/// - orient_polygon_soup keeps the orientation of the first polygon of each
///   component and propagates it, so one inward face listed first would turn a
///   whole closed mesh inside out. We therefore flip back every consistently
///   oriented component in which CGAL reversed more than half of the polygons:
///   the input's majority orientation wins.
/// - CGAL duplicates points at non-manifold vertices; the copies are mapped
///   back to the original vertex, so the vertex set stays the welded input.
void orient(Soup& soup) {
  std::vector<std::size_t> original;  // position in soup.polygons of each oriented polygon
  std::vector<Polygon> polygons;
  for (std::size_t f = 0; f < soup.polygons.size(); ++f) {
    Polygon sorted = soup.polygons[f];
    std::sort(sorted.begin(), sorted.end());
    if (std::adjacent_find(sorted.begin(), sorted.end()) != sorted.end()) continue;
    original.push_back(f);
    polygons.push_back(soup.polygons[f]);
  }
  if (polygons.empty()) return;

  const std::size_t vertex_count = soup.points.size();
  OrientationLog log;
  log.reversed.assign(polygons.size(), 0);
  OrientationVisitor visitor;
  visitor.log = &log;
  PMP::orient_polygon_soup(soup.points, polygons, CGAL::parameters::visitor(visitor));

  std::vector<std::size_t> copy_of(soup.points.size() - vertex_count);
  for (const auto& [vertex, copy] : log.copies) copy_of[copy - vertex_count] = vertex;
  for (Polygon& polygon : polygons)
    for (std::size_t& v : polygon)
      if (v >= vertex_count) v = copy_of[v - vertex_count];
  soup.points.resize(vertex_count);

  // Components of polygons glued along edges used exactly twice, in opposite
  // directions. An edge use: (smaller vertex, larger vertex, polygon, runs upwards).
  using EdgeUse = std::tuple<std::size_t, std::size_t, std::size_t, bool>;
  std::vector<EdgeUse> edges;
  for (std::size_t p = 0; p < polygons.size(); ++p) {
    const Polygon& polygon = polygons[p];
    for (std::size_t k = 0; k < polygon.size(); ++k) {
      const std::size_t u = polygon[k], v = polygon[(k + 1) % polygon.size()];
      edges.emplace_back(std::min(u, v), std::max(u, v), p, u < v);
    }
  }
  std::sort(edges.begin(), edges.end());
  std::vector<std::size_t> parent(polygons.size());
  for (std::size_t p = 0; p < parent.size(); ++p) parent[p] = p;
  for (std::size_t i = 0; i < edges.size();) {
    std::size_t j = i;
    while (j < edges.size() && std::get<0>(edges[j]) == std::get<0>(edges[i]) &&
           std::get<1>(edges[j]) == std::get<1>(edges[i]))
      ++j;
    if (j - i == 2 && std::get<3>(edges[i]) != std::get<3>(edges[i + 1]))
      parent[find_root(parent, std::get<2>(edges[i]))] =
          find_root(parent, std::get<2>(edges[i + 1]));
    i = j;
  }
  std::vector<std::size_t> total(polygons.size(), 0), reversed(polygons.size(), 0);
  for (std::size_t p = 0; p < polygons.size(); ++p) {
    const std::size_t root = find_root(parent, p);
    ++total[root];
    reversed[root] += log.reversed[p] ? 1 : 0;
  }
  for (std::size_t p = 0; p < polygons.size(); ++p) {
    const std::size_t root = find_root(parent, p);
    if (2 * reversed[root] > total[root]) std::reverse(polygons[p].begin(), polygons[p].end());
    soup.polygons[original[p]] = std::move(polygons[p]);
  }
}

// ---------------------------------------------------------------------------
// Triangulation.

Eigen::Vector3d to_eigen(const Point& p) { return Eigen::Vector3d(p.x(), p.y(), p.z()); }

/// Triangulates the polygons into `mesh` (see read_mesh for the rules).
void triangulate(const Soup& soup, Mesh& mesh) {
  mesh.positions.reserve(soup.points.size());
  for (const Point& p : soup.points) mesh.positions.push_back(to_eigen(p));
  mesh.triangles.reserve(soup.polygons.size());
  std::vector<int> source;
  source.reserve(soup.polygons.size());
  const auto add = [&](std::size_t a, std::size_t b, std::size_t c, std::size_t face) {
    mesh.triangles.push_back({static_cast<int>(a), static_cast<int>(b), static_cast<int>(c)});
    source.push_back(static_cast<int>(face));
  };
  for (std::size_t f = 0; f < soup.polygons.size(); ++f) {
    const Polygon& p = soup.polygons[f];
    if (p.size() == 4) {
      // Quad: cut along the diagonal that stays inside (the two halves face the
      // same way); when both or neither do (convex or warped quad), along the
      // shorter one.
      const auto& x = mesh.positions;
      const Eigen::Vector3d &a = x[p[0]], &b = x[p[1]], &c = x[p[2]], &d = x[p[3]];
      const bool ac_inside = (b - a).cross(c - a).dot((c - a).cross(d - a)) > 0;
      const bool bd_inside = (c - b).cross(d - b).dot((d - b).cross(a - b)) > 0;
      const bool use_ac =
          ac_inside != bd_inside ? ac_inside : (c - a).squaredNorm() <= (d - b).squaredNorm();
      if (use_ac) {
        add(p[0], p[1], p[2], f);
        add(p[0], p[2], p[3], f);
      } else {
        add(p[1], p[2], p[3], f);
        add(p[1], p[3], p[0], f);
      }
    } else if (p.size() == 3 || p.size() > 200) {
      // Triangle, or (for the rare huge polygon, where the optimal search is
      // cubic) a fan from the first vertex.
      for (std::size_t k = 1; k + 1 < p.size(); ++k) add(p[0], p[k], p[k + 1], f);
    } else {
      // CGAL's optimal polyline triangulation (least worst dihedral angle,
      // then least area): for a planar polygon, convex or not, a triangle
      // outside it would fold over, so the result lies inside. Falls back to
      // a fan if it does not give n − 2 triangles.
      std::vector<Point> ring;
      ring.reserve(p.size());
      for (std::size_t v : p) ring.push_back(soup.points[v]);
      std::vector<CGAL::Triple<int, int, int>> tris;
      try {
        CGAL::Polygon_mesh_processing::triangulate_hole_polyline(ring, std::back_inserter(tris));
      } catch (const std::exception&) {
        tris.clear();
      }
      if (tris.size() == p.size() - 2) {
        for (const auto& t : tris) add(p[t.first], p[t.second], p[t.third], f);
      } else {
        for (std::size_t k = 1; k + 1 < p.size(); ++k) add(p[0], p[k], p[k + 1], f);
      }
    }
  }
  mesh.input_face_count = soup.polygons.size();
  if (mesh.triangles.size() != soup.polygons.size()) mesh.source_face = std::move(source);
}

// ---------------------------------------------------------------------------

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
  std::ostringstream buffer;
  buffer << in.rdbuf();
  if (in.bad()) fail(path, std::string("cannot read file (") + std::strerror(errno) + ")");
  return std::move(buffer).str();
}

}  // namespace

/// Reads OFF, OBJ, PLY or STL through CGAL, checks the result, welds identical
/// points, orients the polygons consistently and triangulates them:
/// triangles are kept, quads are cut along their inner (else shorter) diagonal,
/// larger ones get CGAL's optimal polyline triangulation. Nothing is removed:
/// zero-area, duplicate and non-manifold faces and isolated vertices are kept.
Mesh read_mesh(const std::string& path) {
  const Format format = format_of(path);
  std::string content = read_file(path);
  // A UTF-8 byte-order mark (some Windows editors write one) is not content.
  // (A binary STL's 80-byte header may hold anything, but its records hold
  // NUL bytes; an ASCII STL has none.)
  if (content.rfind("\xEF\xBB\xBF", 0) == 0 &&
      (format != Format::stl || content.find('\0') == std::string::npos))
    content.erase(0, 3);
  if (content.empty()) fail(path, "file is empty");
  if (format == Format::ply)
    if (auto problem = check_ply_header(content)) fail(path, *problem);
  if (format == Format::stl)
    if (auto problem = check_binary_stl_coordinates(content)) fail(path, *problem);
  if (format == Format::obj) prepare_obj(content);
  // ASCII STL keywords are case-insensitive in practice ("SOLID", "Facet"),
  // CGAL's reader knows only lower case (else it reads the text as binary).
  if (format == Format::stl && content.find('\0') == std::string::npos) {
    const std::size_t start = content.find_first_not_of(" \t\r\n\v\f");
    if (start != std::string::npos && content.size() - start >= 5) {
      std::string head = content.substr(start, 5);
      for (char& c : head) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
      if (head == "solid")
        for (char& c : content) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
    }
  }
  // CGAL's OFF reader truncates "3.7" to an index and stops at the declared
  // face count: check every line first (a binary OFF is skipped by the scan).
  if (format == Format::off)
    if (auto problem = scan_off(content)) fail(path, *problem);

  const std::string cannot_parse =
      std::string("cannot parse ") + format_name(format) + " content (truncated or garbled file)";
  Soup soup;
  try {
    if (!read_soup(format, content, soup)) {
      if (auto problem = diagnose(format, content)) fail(path, *problem);
      fail(path, cannot_parse);
    }
    if (auto problem = check_soup(soup, format)) {
      if (auto precise = diagnose(format, content)) fail(path, *precise);
      fail(path, *problem);
    }
    content = std::string();

    if (soup.points.size() > static_cast<std::size_t>(std::numeric_limits<int>::max()) ||
        soup.polygons.size() > static_cast<std::size_t>(std::numeric_limits<int>::max()))
      fail(path, "mesh too large (" + std::to_string(soup.points.size()) + " vertices, " +
                     std::to_string(soup.polygons.size()) + " faces)");
    PMP::merge_duplicate_points_in_polygon_soup(soup.points, soup.polygons);
    orient(soup);
    Mesh mesh;
    triangulate(soup, mesh);
    return mesh;
  } catch (const InputError&) {
    throw;
  } catch (const std::bad_alloc&) {
    fail(path, "not enough memory to read the file");
  } catch (const std::exception& e) {  // a CGAL assertion in the clean-up steps
    std::string what = e.what();
    std::replace(what.begin(), what.end(), '\n', ' ');
    fail(path, "cannot process the mesh (" + what + ")");
  }
}

}  // namespace hvsa
