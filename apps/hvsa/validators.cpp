// Command-line validators whose messages say what is wrong in plain words
// (CLI11's own print ranges up to the largest double).
#include <cmath>
#include <sstream>
#include <optional>
#include <stdexcept>
#include <string>

#include "commands.h"

namespace hvsa::cli {

namespace {

/// The whole of `text` as an integer, or nothing.
std::optional<long long> parse_integer(const std::string& text) {
  try {
    std::size_t used = 0;
    const long long v = std::stoll(text, &used);
    if (used == text.size()) return v;
  } catch (const std::exception&) {
  }
  return std::nullopt;
}

/// The whole of `text` as a number (nan and inf included), or nothing.
std::optional<double> parse_number(const std::string& text) {
  try {
    std::size_t used = 0;
    const double v = std::stod(text, &used);
    if (used == text.size()) return v;
  } catch (const std::exception&) {
  }
  return std::nullopt;
}

}  // namespace

CLI::Validator at_least(long long min, long long max) {
  return CLI::Validator(
      [min, max](std::string& value) -> std::string {
        const auto v = parse_integer(value);
        if (!v) return "expected an integer, got '" + value + "'";
        if (*v < min) return "must be at least " + std::to_string(min) + ", got " + value;
        if (*v > max) return "must be at most " + std::to_string(max) + ", got " + value;
        return {};
      },
      "INT>=" + std::to_string(min));
}
CLI::Validator finite_non_negative() {
  return CLI::Validator(
      [](std::string& value) -> std::string {
        const auto parsed = parse_number(value);
        if (!parsed) return "expected a number, got '" + value + "'";
        const double v = *parsed;
        if (!std::isfinite(v) || v < 0) return "must be a finite number >= 0, got " + value;
        return {};
      },
      "NUMBER>=0");
}

CLI::Validator finite_above(double low, double high, bool low_included) {
  return CLI::Validator(
      [low, high, low_included](std::string& value) -> std::string {
        const auto parsed = parse_number(value);
        if (!parsed) return "expected a number, got '" + value + "'";
        const double v = *parsed;
        if (!std::isfinite(v) || !(low_included ? v >= low : v > low) || !(v <= high)) {
          std::ostringstream range;
          range << "must be a finite number " << (low_included ? ">= " : "> ") << low;
          if (std::isfinite(high)) range << " and <= " << high;
          return range.str() + ", got " + value;
        }
        return {};
      },
      "NUMBER");
}

CLI::Validator between(long long min, long long max) {
  return CLI::Validator(
      [min, max](std::string& value) -> std::string {
        const auto v = parse_integer(value);
        if (!v)
          return "expected an integer from " + std::to_string(min) + " to " + std::to_string(max) +
                 ", got '" + value + "'";
        if (*v < min || *v > max)
          return "must be from " + std::to_string(min) + " to " + std::to_string(max) + ", got " + value;
        return {};
      },
      "INT in [" + std::to_string(min) + ", " + std::to_string(max) + "]");
}

CLI::Validator uint64_seed() {
  return CLI::Validator(
      [](std::string& value) -> std::string {
        if (value.empty() || value.find_first_not_of("0123456789") != std::string::npos)
          return "expected a non-negative integer, got '" + value + "'";
        if (value.size() > 20 || (value.size() == 20 && value > "18446744073709551615"))
          return "larger than 18446744073709551615";
        return {};
      },
      "UINT64");
}

}  // namespace hvsa::cli
