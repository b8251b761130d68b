// OFF guards. CGAL's OFF reader resizes its arrays to the counts of the header
// up front, doubles the edge count in an int, truncates "3.7" to an index,
// accepts faces of 0..2 vertices and stops at the declared face count: every
// line of an ASCII OFF is checked before CGAL reads it (a binary OFF only for
// its edge count; the sizes are checked in read_soup.cpp). The scanner follows
// CGAL's reading closely enough to point at the offending line.
#include <algorithm>
#include <cctype>
#include <cstdlib>
#include <cstring>
#include <limits>
#include <sstream>

#include "io/guard.h"

namespace hvsa::io {

/// Whether the counts of an OFF header (ASCII or binary) are ones CGAL can
/// take without a signed overflow: an edge count it doubles in an int, and
/// vertex and face counts from which it estimates a halfedge count in an int
/// (a binary header can also hold negative counts). Vertex plus face counts
/// beyond the file size cannot be honest, and off_header_is_plausible would
/// reject them anyway. Reads the header the way CGAL does (stream
/// extraction, so "12-5" is two numbers); true when there is no count to
/// read, as CGAL then fails by itself.
bool off_counts_are_sane(std::string_view text) {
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
  long long counts[3] = {0, 0, 0};  // [dimension,] vertices, faces
  long long edges = 0;
  if (std::isdigit(static_cast<unsigned char>(c))) {
    in.putback(c);
    int count = 0;
    for (int k = 0; k < before_edges; ++k) {
      if (!(in >> count)) return true;
      counts[k] = count;
    }
    if (!(in >> edges)) return true;
  } else {  // "BINARY": big-endian int32 counts after the end of the line
    if (c != '\n') in.ignore(std::numeric_limits<std::streamsize>::max(), '\n');
    if (!in) return true;
    const auto word_at = [&](std::size_t at) {
      std::uint32_t word = 0;
      for (std::size_t k = 0; k < 4; ++k)
        word = (word << 8) | static_cast<unsigned char>(text[at + k]);
      return static_cast<long long>(static_cast<std::int32_t>(word));
    };
    const std::streamoff position = in.tellg();
    if (position < 0) return true;  // no end of line: CGAL fails by itself
    const std::size_t start = static_cast<std::size_t>(position);
    for (int k = 0; k < before_edges; ++k) {
      if (start + 4 * k + 4 > text.size()) return true;
      counts[k] = word_at(start + 4 * k);
    }
    const std::size_t at = start + 4 * before_edges;
    if (at + 4 > text.size()) return true;
    edges = word_at(at);
  }
  const long long vertices = counts[before_edges - 2], faces = counts[before_edges - 1];
  if (vertices < 0 || faces < 0 || vertices + faces > static_cast<long long>(text.size()))
    return false;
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

}  // namespace hvsa::io

namespace hvsa::io {

void prepare_off(std::string& text) {
  Lines lines(text);
  std::string_view line;
  std::vector<std::string_view> tokens;
  do {
    if (!lines.next(line)) return;
    split_into(strip_comment(line), tokens);
  } while (tokens.empty());
  const std::string_view keyword = tokens[0];
  if (keyword.size() < 3) return;
  const std::string_view prefix = keyword.substr(0, keyword.size() - 3);
  if (tokens.size() > 1 && tokens[1] == "BINARY") return;  // colours and textures are binary floats there
  // What CGAL's header parser reads as textures and colours: a leading ST,
  // then a C.
  std::size_t drop = prefix.substr(0, 2) == "ST" ? 2 : 0;
  if (drop < prefix.size() && prefix[drop] == 'C') ++drop;
  if (drop == 0) return;
  // Only a keyword CGAL accepts ([ST][C][N][4][n]OFF) is changed: "CCnOFF"
  // must not become "CnOFF".
  std::string_view rest = prefix.substr(drop);
  for (const char flag : {'N', '4', 'n'})
    if (!rest.empty() && rest.front() == flag) rest.remove_prefix(1);
  if (!rest.empty()) return;
  const std::size_t at = static_cast<std::size_t>(keyword.data() - text.data());
  text.erase(at, drop);
  text.insert(at + keyword.size() - drop, drop, ' ');
}

}  // namespace hvsa::io
