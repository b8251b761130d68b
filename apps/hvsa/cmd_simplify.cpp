// `hvsa simplify`: classic Garland–Heckbert QEM decimation, the baseline the
// structure-preserving remesher is compared with.
#include <chrono>
#include <cstdio>
#include <functional>
#include <filesystem>
#include <memory>
#include <string>

#include "commands.h"
#include "progress_line.h"
#include "threads.h"
#include "hvsa/errors.h"
#include "atomic_file.h"
#include "hvsa/io.h"
#include "hvsa/remesh.h"
#include "outputs.h"

namespace hvsa::cli {
namespace {

struct SimplifyArgs {
  std::string mesh, output;
  long long faces = 0;
  bool quiet = false;
  int threads = 0;
};

int run_simplify(const SimplifyArgs& a) {
  const ThreadLimit thread_limit(a.threads);
  if (a.output.empty()) throw UsageError("-o: the output file name is empty");
  if (std::filesystem::path(a.output).extension() != ".ply")
    throw UsageError("-o " + a.output + ": the output is written as PLY; name it *.ply");
  if (std::filesystem::is_directory(a.output))
    throw InputError(a.output + ": is a directory");
  const Mesh mesh = read_mesh_shown(a.mesh, a.quiet);
  Mesh coarse;
  {
    ProgressLine line("simplify", a.quiet);
    coarse = simplify_qem(mesh, static_cast<std::size_t>(a.faces), line.callback());
  }
  write_file_atomically(a.output, colored_ply(coarse, {}));
  if (!a.quiet)
    std::fprintf(stderr, "hvsa: %zu -> %zu triangles%s -> %s\n", mesh.num_faces(), coarse.num_faces(),
                 coarse.num_faces() > std::size_t(a.faces) ? " (no further collapse allowed)" : "",
                 a.output.c_str());
  return 0;
}

}  // namespace

Command add_simplify_command(CLI::App& parent) {
  auto args = std::make_shared<SimplifyArgs>();
  auto* cmd = parent.add_subcommand(
      "simplify", "Decimate MESH by classic Garland-Heckbert QEM edge collapse to at most "
                  "--faces triangles and write it as PLY");
  cmd->add_option("MESH", args->mesh, "Input mesh: .off, .obj, .ply or .stl")->required();
  cmd->add_option("--faces", args->faces, "Target number of triangles")
      ->required()
      ->check(at_least(1, std::numeric_limits<long long>::max()));
  cmd->add_option("-o,--output", args->output, "Output mesh (.ply)")->required();
  add_threads_option(cmd, args->threads);
  cmd->add_flag("-q,--quiet", args->quiet, "No summary on stderr");
  return {cmd, [args] { return run_simplify(*args); }};
}

}  // namespace hvsa::cli
