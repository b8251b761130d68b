#include "io/guard.h"

#include <cctype>
#include <charconv>
#include <cmath>
#include <cstdlib>
#include <system_error>

#include "hvsa/errors.h"

namespace hvsa::io {

[[noreturn]] void fail(const std::string& path, const Problem& problem) {
  std::string message = path;
  if (problem.line > 0) message += ":" + std::to_string(problem.line);
  message += ": " + problem.text;
  throw InputError(message);
}

[[noreturn]] void fail(const std::string& path, const std::string& text) {
  fail(path, Problem{0, text});
}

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

std::string quote(std::string_view text) {
  std::string shown(text.substr(0, 40));
  if (text.size() > 40) shown += "...";
  for (char& c : shown)
    if (!std::isprint(static_cast<unsigned char>(c))) c = '?';
  return "'" + shown + "'";
}

std::string join(const std::vector<std::string_view>& tokens, std::size_t first) {
  std::string joined;
  for (std::size_t i = first; i < tokens.size(); ++i) {
    if (!joined.empty()) joined += ' ';
    joined += tokens[i];
  }
  return joined;
}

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

std::uint32_t read_le32(std::string_view bytes, std::size_t at) {
  std::uint32_t value = 0;
  for (int i = 3; i >= 0; --i)
    value = (value << 8) | static_cast<unsigned char>(bytes[at + static_cast<std::size_t>(i)]);
  return value;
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

}  // namespace hvsa::io
