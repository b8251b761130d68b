// What the format guards share: a problem found in a file, the message it
// makes, and a small tokenizer for the line scanners. Each format has its own
// guard (off_guard.cpp, obj_guard.cpp, ply_guard.cpp, stl_guard.cpp), declared
// here; read_mesh.cpp describes when each one runs and why.
#pragma once
#include <algorithm>
#include <cstddef>
#include <cstdint>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "io/format.h"

namespace hvsa::io {

/// A problem found in a file; line 0 means "no line to point at".
struct Problem {
  std::size_t line = 0;
  std::string text;
};

/// \throw InputError "PATH:LINE: text" (or "PATH: text" for line 0).
[[noreturn]] void fail(const std::string& path, const Problem& problem);
[[noreturn]] void fail(const std::string& path, const std::string& text);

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

inline bool is_blank(char c) {
  return c == ' ' || c == '\t' || c == '\r' || c == '\v' || c == '\f' || c == '\n';
}

/// Tokens of a line into `tokens` (reused: scanning a file allocates once).
void split_into(std::string_view line, std::vector<std::string_view>& tokens);
std::vector<std::string_view> split(std::string_view line);
std::string_view strip_comment(std::string_view line);
/// Quotes a token or a line for a message, shortened so the message stays readable.
std::string quote(std::string_view text);
std::string join(const std::vector<std::string_view>& tokens, std::size_t first = 0);

enum class Number { ok, garbled, non_finite };
Number parse_coordinate(std::string_view token);
bool parse_integer(std::string_view token, long long& value);
/// Checks the first `count` tokens of a vertex line, starting at `first`.
std::optional<Problem> check_coordinates(const std::vector<std::string_view>& tokens,
                                         std::size_t first, std::size_t count, std::size_t line);
/// Little-endian 32-bit word at byte `at`.
std::uint32_t read_le32(std::string_view bytes, std::size_t at);

// ---------------------------------------------------------------------------
// The guards of each format.

// OFF (off_guard.cpp).
/// CGAL doubles the edge count of an OFF header in an int: larger counts overflow.
constexpr long long max_off_edges = 1LL << 29;
/// Whether the counts of an OFF header (ASCII or binary) are ones CGAL can
/// take without a signed overflow (edges doubled, halfedges estimated from
/// the vertex and face counts, in ints).
bool off_counts_are_sane(std::string_view text);
/// Every line of an ASCII OFF file (a binary OFF is skipped).
std::optional<Problem> scan_off(std::string_view text);
/// After scan_off: an ASCII OFF with textures or colours ("STOFF", "COFF",
/// "STCNOFF", ...) loses the ST and the C of its keyword (padded with spaces:
/// same length, same lines), so that CGAL reads neither. hvsa drops them
/// anyway, and CGAL 5.5 converts out-of-range colour values to unsigned char
/// (undefined behaviour), indexes its colour map with negative values, and
/// reads texture coordinates at an index computed from uninitialized members
/// (no C) or past the end of the line.
void prepare_off(std::string& text);

// OBJ (obj_guard.cpp).
/// Only after CGAL or our checks failed: the offending line.
std::optional<Problem> scan_obj(std::string_view text);
/// OBJ text as CGAL's reader can take it (tabs, "l" lines); same length and lines.
void prepare_obj(std::string& text);

// STL (stl_guard.cpp).
/// Only after CGAL or our checks failed: ASCII line scan or binary size check.
std::optional<Problem> diagnose_stl(std::string_view bytes);
/// Before CGAL: record count and finite vertex floats of a binary STL.
std::optional<Problem> check_binary_stl_coordinates(std::string_view bytes);
/// Before CGAL: an ASCII STL's keywords in lower case, the only case CGAL knows.
void prepare_stl(std::string& content);

// PLY (ply_guard.cpp).
/// Before CGAL: the header, and a walk of the data through its lists.
std::optional<Problem> check_ply_header(std::string_view bytes);

/// The precise message for a file CGAL or our checks rejected, if a scanner
/// finds one (the PLY header was checked up front).
std::optional<Problem> diagnose(Format format, std::string_view content);

}  // namespace hvsa::io
