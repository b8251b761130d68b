// OBJ guards. CGAL 5.5's OBJ reader accepts face index n+1 (off by one in its
// range check) and index 0, reads "f 1 2 abc" as a 2-gon, skips to the next
// ' ' after each face index (so tabs break it) and rejects polyline
// statements "l": the text is adapted before CGAL reads it, and scanned for
// a precise message after CGAL or our checks failed.
#include <algorithm>
#include <iterator>
#include <string>

#include "io/guard.h"

namespace hvsa::io {
namespace {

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

}  // namespace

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

}  // namespace hvsa::io
