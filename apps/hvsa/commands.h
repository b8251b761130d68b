// The subcommands of the hvsa command line. Each registers its options on the
// parent app and returns what to run when it is chosen; main() parses and
// maps errors to exit codes (0 ok, 1 bad data, 2 bad usage).
#pragma once
#include <CLI/CLI.hpp>
#include <limits>
#include <functional>

namespace hvsa::cli {

struct Command {
  CLI::App* app = nullptr;
  std::function<int()> run;  ///< returns the exit code; throws InputError / UsageError
};

Command add_approximate_command(CLI::App& parent);
Command add_simplify_command(CLI::App& parent);
Command add_distance_command(CLI::App& parent);
Command add_render_command(CLI::App& parent);
Command add_export_step_command(CLI::App& parent);

/// Integer option >= min, with a plain message otherwise.
CLI::Validator at_least(long long min, long long max = std::numeric_limits<int>::max());
/// Finite number >= 0.
CLI::Validator finite_non_negative();
/// A finite number in (low, high], or [low, high] when low_included.
CLI::Validator finite_above(double low, double high = std::numeric_limits<double>::infinity(),
                            bool low_included = false);
/// Integer option in [min, max].
CLI::Validator between(long long min, long long max);
/// A seed: a non-negative integer that fits 64 bits (CLI11 alone reads "-1"
/// into an unsigned integer as 2^64 - 1).
CLI::Validator uint64_seed();

}  // namespace hvsa::cli
