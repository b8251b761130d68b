// `hvsa distance`: how far two surfaces are from each other (Hausdorff, mean,
// RMS, both ways), as JSON on stdout or in a file.
#include <chrono>
#include <cstdio>
#include <filesystem>
#include <iostream>
#include <memory>
#include <nlohmann/json.hpp>
#include <string>

#include "atomic_file.h"
#include "commands.h"
#include "distance_file.h"
#include "threads.h"
#include "hvsa/distance.h"
#include "hvsa/errors.h"
#include "hvsa/io.h"

namespace hvsa::cli {
namespace {

namespace fs = std::filesystem;
using Clock = std::chrono::steady_clock;

struct DistanceArgs {
  std::string a, b, output;
  bool to_file = false;  ///< -o given (an empty name is then an error, not stdout)
  long long samples = static_cast<long long>(DistanceOptions{}.samples);
  std::uint64_t seed = 0;
  bool quiet = false;
  int threads = 0;
};

/// Reads a mesh and checks here what measure_distance would reject, so that
/// the message names the file.
Mesh read_surface(const std::string& path) {
  Mesh mesh = read_mesh(path);
  for (double area : face_areas(mesh))
    if (area > 0) return mesh;
  throw InputError(path + ": mesh has no face of positive area");
}

int run_distance(const DistanceArgs& args) {
  const ThreadLimit thread_limit(args.threads);
  const auto start = Clock::now();
  if (args.to_file && args.output.empty()) throw UsageError("-o: the output file name is empty");
  if (args.to_file) {
    // Checked before the work, which may be long.
    std::error_code ec;
    if (fs::equivalent(args.output, args.a, ec))
      throw UsageError("-o: the output file is the first mesh");
    if (fs::equivalent(args.output, args.b, ec))
      throw UsageError("-o: the output file is the second mesh");
    if (fs::is_directory(args.output, ec)) throw InputError(args.output + ": is a directory");
  }
  const Mesh a = read_surface(args.a);
  const Mesh b = read_surface(args.b);
  validate(a, args.a);  // errors name the file (measure_distance knows no names)
  validate(b, args.b);
  DistanceOptions options;
  options.samples = static_cast<std::size_t>(args.samples);
  options.seed = args.seed;
  const DistanceReport r = measure_distance(a, b, options);
  const double seconds = std::chrono::duration<double>(Clock::now() - start).count();

  // ordered: the keys read top-down from inputs to results.
  nlohmann::ordered_json report = {{"a", args.a}, {"b", args.b}};
  report.update(distance_json(r));
  report["seconds"] = seconds;
  const std::string text = report.dump(2) + "\n";
  if (args.output.empty())
    std::cout << text << std::flush;
  else
    write_file_atomically(args.output, text);
  if (!args.quiet)
    std::fprintf(stderr, "hvsa: hausdorff %.6g (%.4g %% of the diagonal), rms %.6g, %.3f s%s%s\n",
                 r.hausdorff, 100 * r.hausdorff / r.diagonal, r.rms, seconds,
                 args.output.empty() ? "" : " -> ", args.output.c_str());
  return 0;
}

}  // namespace

Command add_distance_command(CLI::App& parent) {
  auto args = std::make_shared<DistanceArgs>();
  DistanceArgs& a = *args;
  auto* cmd = parent.add_subcommand(
      "distance", "Distances between the surfaces A and B (Hausdorff, mean and RMS, each way), "
                  "from dense samples, as JSON; relative values are divided by the "
                  "bounding-box diagonal of A");
  cmd->add_option("A", a.a, "First mesh: .off, .obj, .ply or .stl")->required();
  cmd->add_option("B", a.b, "Second mesh")->required();
  cmd->add_option("--samples", a.samples,
                  "Points spread over each surface by area, on top of its vertices and edge "
                  "midpoints")
      ->check(between(0, 100000000))
      ->capture_default_str();
  cmd->add_option("--seed", a.seed, "Seed of the sample positions (same seed, same output)")
      ->check(uint64_seed())
      ->capture_default_str();
  auto* output = cmd->add_option("-o,--output", a.output,
                                 "Write the JSON to this file (atomically) instead of stdout");
  add_threads_option(cmd, a.threads);
  cmd->add_flag("-q,--quiet", a.quiet, "No summary on stderr");
  return {cmd, [args, output] {
            args->to_file = output->count() > 0;
            return run_distance(*args);
          }};
}

}  // namespace hvsa::cli
