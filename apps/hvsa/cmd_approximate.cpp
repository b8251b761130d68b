// `hvsa approximate`: partition a mesh, fit proxies, write the outputs.
#include <atomic>
#include <chrono>
#include <cstdio>
#include <filesystem>
#include <future>
#include <unistd.h>
#include <optional>
#include <iostream>
#include <map>
#include <cmath>
#include <sstream>
#include <stdexcept>

#include "hvsa/approximate.h"
#include "hvsa/distance.h"
#include "hvsa/projection.h"
#include "hvsa/remesh.h"
#include "hvsa/errors.h"
#include "atomic_file.h"
#include "hvsa/io.h"
#include "commands.h"
#include "json_file.h"
#include "labels_file.h"
#include "outputs.h"
#include "progress_line.h"
#include "proxies_file.h"
#include "report_file.h"
#include "step_output.h"
#include "approximate_run.h"
#include "threads.h"

namespace hvsa::cli {
namespace {

namespace fs = std::filesystem;
using Clock = std::chrono::steady_clock;


double since(Clock::time_point t) {
  return std::chrono::duration<double>(Clock::now() - t).count();
}


// `known`: the projection's error when it is already measured with
// a.distance (-k auto confirms its pick so), measured again otherwise.
Derived derive(const ApproximateArgs& a, const hvsa::Mesh& mesh, const hvsa::Result& result,
               const hvsa::DistanceReport* known = nullptr) {
  Derived d;
  auto t = Clock::now();
  d.projected = hvsa::project_vertices(mesh, result);
  d.seconds_project = since(t);
  t = Clock::now();
  const std::size_t target =
      a.faces == "auto" ? 16 * result.regions.size() : static_cast<std::size_t>(std::stoll(a.faces));
  if (a.remesh_variant == "paper") {
    d.remesh_options = hvsa::RemeshOptions::paper(target);
    d.remesh_options.source = a.remesh.source;
  } else {
    d.remesh_options = a.remesh;
    d.remesh_options.target_faces = target;
  }
  {
    hvsa::cli::ProgressLine line("remesh", a.quiet);
    if (!a.quiet)
      d.remesh_options.progress = [&](const hvsa::RemeshProgress& p) { line.update(p.fraction, p.phase); };
    d.remeshed = hvsa::remesh(mesh, result, d.remesh_options);
  }
  d.seconds_remesh = since(t);
  if (a.distance.samples > 0) {
    t = Clock::now();
    hvsa::DistanceOptions dopt = a.distance;
    hvsa::cli::ProgressLine line("errors: projected.ply and remeshed.ply against the input", a.quiet);
    dopt.progress = line.callback();
    // One search tree of the input for both.
    std::vector<const hvsa::Mesh*> others;
    if (!known) others.push_back(&d.projected);
    if (d.remeshed.mesh.num_faces() > 0) others.push_back(&d.remeshed.mesh);
    const auto errors = others.empty() ? std::vector<hvsa::DistanceReport>{}
                                       : hvsa::measure_distances(mesh, others, dopt);
    d.projected_error = known ? *known : errors[0];
    if (d.remeshed.mesh.num_faces() > 0) d.remeshed_error = errors.back();
    d.seconds_errors = since(t);
  }
  return d;
}



void write_outputs(const ApproximateArgs& a, const hvsa::Options& opt, const hvsa::Mesh& mesh,
                   const hvsa::Result& result, const Derived& derived, const StepExport& step,
                   double read_seconds, Clock::time_point start, Clock::time_point write_start);

// Fails before the work when OUTDIR cannot be made: its nearest existing
// ancestor must be a directory we can create entries in (tried with an
// empty directory that is removed at once, so nothing is left behind).
void check_can_create(const std::string& outdir) {
  fs::path p = fs::absolute(outdir);
  while (!p.empty() && !fs::exists(p) && p != p.parent_path()) p = p.parent_path();
  if (fs::exists(outdir)) return;  // a directory: checked by the caller
  if (!fs::is_directory(p))
    throw hvsa::InputError(outdir + ": cannot create directory (" + p.string() +
                           " is not a directory)");
  const fs::path probe = p / (".hvsa-probe-" + std::to_string(::getpid()));
  std::error_code ec;
  if (!fs::create_directory(probe, ec) || ec)
    throw hvsa::InputError(outdir + ": cannot create directory (" +
                           (ec ? ec.message() : std::string("not writable")) + " in " + p.string() + ")");
  fs::remove(probe, ec);
}

int run_approximate(const ApproximateArgs& a) {
  const auto start = Clock::now();
  const ThreadLimit thread_limit(a.threads);
  hvsa::Options opt = a.opt;
  check_tolerance_args(a.tolerance);
  if (!a.tolerance.automatic()) opt.proxies = std::stoi(a.tolerance.k);
  if (a.teleports != "all") opt.max_teleports = std::stoi(a.teleports);
  opt.primitives.types = 0;
  {
    std::stringstream list(a.primitives);
    std::string name;
    int count = 0;
    while (std::getline(list, name, ',')) {
      const auto type = hvsa::proxy_type_named(name);
      if (!type) throw hvsa::UsageError("--primitives: unknown type '" + name + "' (expected " +
                                        hvsa::cli::type_names(" or ") + ")");
      opt.primitives.allow(*type);
      ++count;
    }
    if (count == 0) throw hvsa::UsageError("--primitives: empty list");
  }
  hvsa::validate(opt);
  if (a.outdir.empty()) throw hvsa::UsageError("-o: the output directory name is empty");
  if (fs::exists(a.outdir) && !fs::is_directory(a.outdir))
    throw hvsa::InputError(a.outdir + ": output path exists and is not a directory");

  check_can_create(a.outdir);
  const hvsa::Mesh mesh = hvsa::cli::read_mesh_shown(a.mesh, a.quiet);
  const double read_seconds = since(start);
  const hvsa::MeshDefects defects = hvsa::mesh_defects(mesh);
  if (!a.quiet && defects.any()) {
    std::string what;
    const auto add = [&what](std::size_t n, const char* one, const char* many) {
      if (n) what += (what.empty() ? "" : ", ") + std::to_string(n) + " " + (n == 1 ? one : many);
    };
    add(defects.duplicate_triangles, "duplicate triangle", "duplicate triangles");
    add(defects.repeated_vertex_triangles, "triangle with a repeated vertex", "triangles with a repeated vertex");
    add(defects.zero_area_triangles, "zero-area triangle", "zero-area triangles");
    add(defects.non_manifold_edges, "non-manifold edge", "non-manifold edges");
    std::fprintf(stderr,
                 "hvsa: %s: %s, kept as read (report.json mesh.defects; a duplicate weighs twice in the fits, "
                 "a non-manifold edge keeps its regions' STEP faces from being trimmed)\n",
                 a.mesh.c_str(), what.c_str());
  }
  // The engine's phases on one line, timed from the start of the run.
  ProgressLine engine_line("approximate", a.quiet, start);
  if (!a.quiet)
    opt.progress = [&engine_line](const hvsa::Progress& p) {
      const std::string phase = p.stage.empty() ? p.phase : p.stage + " " + p.phase;
      char detail[128] = "";
      if (p.proxies > 0)  // from the seeding on
        std::snprintf(detail, sizeof detail, "proxies %d  iteration %d  energy %.6g  ", p.proxies, p.iteration,
                      p.energy);
      engine_line.show(phase, p.fraction, detail);
    };
  hvsa::Result result;
  std::optional<hvsa::ToleranceResult> search;
  try {
    if (a.tolerance.automatic()) {
      search = run_tolerance_search(a, opt, mesh);
      result = search->result;
    } else {
      result = hvsa::approximate(mesh, opt);
    }
  } catch (const hvsa::InputError& e) {
    throw hvsa::InputError(a.mesh + ": " + e.what());
  }
  engine_line.finish();
  // primitives.step depends on the partition alone, and its making, like
  // the remesh, is mostly serial: with more than one thread allowed it is
  // made on a thread of its own beside the remesh and the errors, and its
  // progress line shows once they are done.
  const bool step_beside =
      tbb::global_control::active_value(tbb::global_control::max_allowed_parallelism) > 1;
  std::atomic<double> step_fraction{0};
  std::future<StepExport> step_future;
  if (step_beside)
    step_future = std::async(std::launch::async, [&] {
      return make_primitives_step(mesh, result.labels, result.regions,
                                  [&](double f) { step_fraction = f; });
    });
  Derived derived = derive(a, mesh, result, search && a.distance.samples > 0 ? &search->distance : nullptr);
  derived.search = std::move(search);
  derived.defects = defects;
  StepExport step;
  {
    ProgressLine line(std::string("step ") + kStepFile, a.quiet);
    if (step_beside) {
      while (step_future.wait_for(std::chrono::milliseconds(100)) != std::future_status::ready)
        line.update(step_fraction);
      step = step_future.get();
    } else {
      step = make_primitives_step(mesh, result.labels, result.regions, line.callback());
    }
  }

  const auto write_start = Clock::now();
  const char* names[] = {"labels.txt",    "proxies.json", "segmentation.ply",
                         "projected.ply", "remeshed.ply", "primitives.step", "report.json"};
  for (const char* name : names) {
    const fs::path p = fs::path(a.outdir) / name;
    if (fs::exists(p) && !fs::is_regular_file(p))
      throw hvsa::InputError(p.string() + ": exists and is not a regular file");
  }
  std::error_code ec;
  fs::create_directories(a.outdir, ec);
  if (ec) throw hvsa::InputError(a.outdir + ": cannot create directory (" + ec.message() + ")");
  try {
    write_outputs(a, opt, mesh, result, derived, step, read_seconds, start, write_start);
  } catch (...) {
    // All or nothing: what this run wrote before the failure goes.
    for (const char* name : names) fs::remove(fs::path(a.outdir) / name, ec);
    throw;
  }
  if (!a.quiet) {
    const hvsa::RemeshResult& rm = derived.remeshed;
    if (!rm.target_reached)
      std::fprintf(stderr, "hvsa: remeshed.ply has %zu triangles: no allowed collapse was left before %zu\n",
                   rm.mesh.num_faces(), derived.remesh_options.target_faces);
    if (rm.structure_relaxed)
      std::fprintf(stderr, "hvsa: remeshed.ply: the structure allowed no fewer triangles; its rules gave "
                           "way to reach %zu (region boundaries may be cut)\n",
                   derived.remesh_options.target_faces);
    if (rm.self_intersecting)
      std::fprintf(stderr, "hvsa: remeshed.ply: %zu triangles cross another one\n", rm.self_intersecting);
  }
  if (!a.quiet)
    std::fprintf(stderr, "hvsa: %zu regions, energy %.6g, %d iterations, %.3f s -> %s\n",
                 result.regions.size(), result.energy, result.iterations, since(start),
                 a.outdir.c_str());
  return 0;
}

void write_outputs(const ApproximateArgs& a, const hvsa::Options& opt, const hvsa::Mesh& mesh,
                   const hvsa::Result& result, const Derived& derived, const StepExport& step,
                   double read_seconds, Clock::time_point start, Clock::time_point write_start) {
  const std::vector<int> labels = hvsa::input_face_labels(mesh, result);
  hvsa::cli::write_labels((fs::path(a.outdir) / "labels.txt").string(), labels);
  hvsa::cli::write_json((fs::path(a.outdir) / "proxies.json").string(),
                        hvsa::cli::proxies_json(result, labels, opt));
  hvsa::cli::write_segmentation((fs::path(a.outdir) / "segmentation.ply").string(), mesh, result,
                                a.color_by == "type");
  hvsa::cli::write_segmentation((fs::path(a.outdir) / "projected.ply").string(), derived.projected,
                                result, a.color_by == "type");
  {
    std::vector<std::array<std::uint8_t, 3>> colors;
    for (int r : derived.remeshed.face_region)
      colors.push_back(a.color_by == "type" ? hvsa::type_colour(type_of(result.regions[r].proxy))
                                            : hvsa::cli::region_color(r));
    write_file_atomically((fs::path(a.outdir) / "remeshed.ply").string(), hvsa::colored_ply(derived.remeshed.mesh,
                                                                     colors));
  }

  nlohmann::json report = approximate_report(a, opt, mesh, result, derived, read_seconds);
  if (derived.search) {
    report["options"]["k"] = "auto";
    report["tolerance"] = tolerance_json(*derived.search, a.tolerance);
  }
  report["step"] = write_primitives_step((fs::path(a.outdir) / kStepFile).string(), step, a.quiet);
  report["seconds"]["step"] = step.seconds;
  report["seconds"]["write"] = since(write_start);
  report["seconds"]["total"] = since(start);
  hvsa::cli::write_json((fs::path(a.outdir) / "report.json").string(), report);
}

}  // namespace

// "all" or a count >= 0 (-1, the old spelling of all, with a warning).
std::string count_or(const std::string& flag, const std::string& word, const std::string& old,
                     long long min, std::string& value) {
  if (value == word) return "";
  if (value == old) {
    std::fprintf(stderr, "hvsa: warning: %s %s is deprecated, write %s %s\n", flag.c_str(), old.c_str(),
                 flag.c_str(), word.c_str());
    value = word;
    return "";
  }
  try {
    std::size_t used = 0;
    const long long n = std::stoll(value, &used);
    if (used == value.size() && n >= min) return "";
  } catch (const std::exception&) {
  }
  return "expected " + word + " or a whole number >= " + std::to_string(min) + " (got '" + value + "')";
}

// An enum option's names, mapped by CLI11's CheckedTransformer; only the
// names are accepted (not the enum's numbers) and shown.
template <class Enum>
CLI::Validator choice(const std::map<std::string, Enum>& names) {
  std::string list;
  for (const auto& [name, value] : names) list += (list.empty() ? "" : ",") + name;
  CLI::Validator mapped = CLI::CheckedTransformer(names);
  return CLI::Validator(
      [mapped, names, list](std::string& value) mutable -> std::string {
        if (!names.count(value)) return "'" + value + "' is not one of {" + list + "}";
        return mapped(value);
      },
      "{" + list + "}");
}

// A value option with its check and its default shown.
template <class T>
CLI::Option* add_value(CLI::App* app, const std::string& flag, T& target, const std::string& help,
                       const CLI::Validator& check) {
  return app->add_option(flag, target, help)->check(check)->capture_default_str();
}

// An enum option: one of `names`, shown as TEXT:{...}=default.
template <class Enum>
CLI::Option* add_choice(CLI::App* app, const std::string& flag, Enum& target,
                        const std::map<std::string, Enum>& names, const std::string& help) {
  std::string shown;
  for (const auto& [name, value] : names)
    if (value == target) shown = name;
  return app->add_option(flag, target, help)->transform(choice(names))->type_name("TEXT")->default_str(shown);
}

Command add_approximate_command(CLI::App& parent) {
  auto args = std::make_shared<ApproximateArgs>();
  ApproximateArgs& a = *args;
  hvsa::Options& o = a.opt;
  auto* approx = parent.add_subcommand(
      "approximate", "Partition MESH into k regions, each fitted by a proxy, and write to OUTDIR "
                     "labels.txt, proxies.json, segmentation.ply, projected.ply (vertices on "
                     "their proxies), remeshed.ply (structure-preserving remesh), primitives.step (one trimmed "
                     "STEP face per region) and report.json "
                     "(energies, timings, Hausdorff and RMS errors)");
  approx->add_option("MESH", a.mesh, "Input mesh: .off, .obj, .ply or .stl (ASCII or binary)")
      ->required();
  approx->add_option("-k,--proxies", a.tolerance.k, "Number of regions (proxies), 1 <= k <= #faces and "
                                                "at least the number of connected components; auto: the "
                                                "fewest that meet --tolerance")
      ->required()
      ->type_name("INT>=1|auto")
      ->check(CLI::Validator([](std::string& v) { return v == "auto" ? std::string() : at_least(1)(v); },
                             "INT>=1|auto"));
  approx->add_option("--tolerance", a.tolerance.tolerance,
                     "-k auto: the error accepted, a fraction of the input's bounding-box diagonal "
                     "(0.005 = 0.5 %), of projected.ply against the input as report.json measures it")
      ->check(finite_above(0));
  approx->add_option("--tolerance-measure", a.tolerance.measure,
                     "-k auto: hausdorff (symmetric Hausdorff distance; default) or rms")
      ->check(CLI::IsMember({"hausdorff", "rms"}))
      ->capture_default_str();
  approx->add_option("--max-proxies", a.tolerance.max_proxies,
                     "-k auto: the search stops at this many proxies (default " +
                         std::to_string(ToleranceArgs::kDefaultMaxProxies) +
                         "); when the tolerance is not met there, the best result is written and "
                         "report.json says so")
      ->check(at_least(1));
  approx->add_option("-o,--output", a.outdir, "Output directory (created if needed)")->required();
  add_choice(approx, "--metric", o.metric,
             std::map<std::string, hvsa::Metric>{
          {"l21", hvsa::Metric::L21}, {"l2", hvsa::Metric::L2}},
                     "Error metric: l21 (normal deviation, CSAD04 L2,1; default) or l2 "
                     "(squared distance)");
  add_choice(approx, "--seeding", o.seeding,
             std::map<std::string, hvsa::Seeding>{
          {"hierarchical", hvsa::Seeding::Hierarchical},
          {"farthest", hvsa::Seeding::Farthest},
          {"random", hvsa::Seeding::Random}},
                     "Initial seeds: hierarchical (proxies doubled each round where the error "
                     "is; default, fast), farthest (one at a time at the worst face; slower) "
                     "or random");
  add_value(approx, "--seed", o.seed, "Seed of every random choice (same seed, same output)",
            uint64_seed());
  // One cap for every phase.
  approx->add_option_function<int>(
            "--max-iters", [&o](int n) { o.planar.max_iterations = o.hybrid.max_iterations = n; },
            "Maximum Lloyd iterations per phase")
      ->check(at_least(1))
      ->default_str(std::to_string(o.planar.max_iterations));
  add_value(approx, "--tol", o.planar.tolerance,
                     "Stop when the relative energy change between two iterations is at most "
                     "this",
            finite_non_negative());
  approx->add_option("--teleports", a.teleports,
                     "Teleport attempts after convergence in each phase: all (up to k) or a count "
                     "(0: none)")
      ->transform(CLI::Validator(
          [](std::string& v) { return count_or("--teleports", "all", "-1", 0, v); }, "all|N"))
      ->capture_default_str();
  approx->add_option("--teleport-batch", o.teleport_batch,
                     "First teleports go in batches of k / this, judged together and halved "
                     "when a batch fails (0: one at a time)")
      ->check(at_least(0))
      ->capture_default_str();
  add_value(approx, "--relaxations", o.relaxations,
                     "Lloyd iterations after each seeding round",
            at_least(0));
  approx->add_option("--teleport-iters", o.planar.teleport_iterations,
                     "Lloyd iterations run after a teleport before it is judged")
      ->check(at_least(1))
      ->capture_default_str();
  add_value(approx, "--patience", o.planar.patience,
                     "Lloyd steps without a new lowest energy tried before stopping (flooding is "
                     "greedy; the best partition is kept)",
            at_least(0));
  add_value(approx, "--hybrid-tol", o.hybrid.tolerance, "--tol for the phases with spheres, cylinders, blends",
            finite_non_negative());
  add_value(approx, "--hybrid-patience", o.hybrid.patience, "--patience for those phases",
            at_least(0));
  approx->add_option("--hybrid-teleport-iters", o.hybrid.teleport_iterations,
                     "--teleport-iters for those phases")
      ->check(at_least(1))
      ->capture_default_str();
  approx->add_option("--curvature-rings", o.curvature_rings,
                     "Rings of faces around a vertex over which the curvature tensor is "
                     "averaged (cylinder axes)")
      ->check(at_least(1))
      ->capture_default_str();
  approx->add_option("--max-radius-ratio", o.fit.max_radius_ratio,
                     "A sphere, cylinder, cone, torus or blend whose radius (a cone: its apex's "
                     "distance) exceeds this many times the RMS "
                     "spread of its region's barycentres is rejected (a plane serves the region)")
      ->check(finite_above(0))
      ->capture_default_str();
  approx->add_option("--type-margin", o.type_margin,
                     "Occam's razor: a type with more parameters (plane < sphere < cylinder < cone "
                     "< torus < blend) replaces a simpler one only when its energy is lower by "
                     "this factor, (1 + margin) times; 0: the lower energy wins")
      ->check(finite_non_negative())
      ->capture_default_str();
  approx->add_option("--max-axis-spread", o.fit.max_axis_spread,
                     "Curvature-axis spread (1 - lambda_max / trace) above which a region is "
                     "isotropic and gets no curvature-axis cylinder")
      ->check(finite_above(0, 1, true))
      ->capture_default_str();
  for (ProxyType t : all_proxy_types())
    if (Primitives{}.allows(t)) a.primitives += (a.primitives.empty() ? "" : ",") + std::string(type_name(t));
  approx->add_option("--primitives", a.primitives,
                     "Comma-separated proxy types a region may take after the planar phase: " +
                         type_names(", ") +
                         " (progressive: planes, then spheres and cylinders, then cones and tori, then "
                         "blends; cones and tori are opt-in)")
      ->capture_default_str();
  approx->add_option("--color-by", a.color_by,
                     "Face colours of segmentation.ply: region (one colour per region) or type (" +
                         type_colours() + ")")
      ->check(CLI::IsMember({"region", "type"}))
      ->capture_default_str();
  approx->add_option("--faces", a.faces,
                     "Triangles of remeshed.ply, the structure-preserving remesh: auto (16 per "
                     "proxy) or a count")
      ->transform(CLI::Validator([](std::string& v) { return count_or("--faces", "auto", "0", 1, v); },
                                 "auto|N"))
      ->capture_default_str();
  add_choice(approx, "--remesh-from", a.remesh.source,
             std::map<std::string, hvsa::RemeshSource>{
          {"input", hvsa::RemeshSource::Input}, {"projected", hvsa::RemeshSource::Projected}},
                     "Decimate the input, or the projected mesh (vertices on their proxies)");
  add_choice(approx, "--remesh-placement", a.remesh.placement,
             std::map<std::string, hvsa::RemeshPlacement>{
          {"quadric", hvsa::RemeshPlacement::Quadric}, {"proxies", hvsa::RemeshPlacement::OnProxies}},
                     "Where a collapse puts its vertex: quadric (the QEM optimum) or proxies (that "
                     "optimum moved onto the region's proxy, or onto both proxies of a boundary, "
                     "when that costs at most 4 times its quadric error)");
  approx->add_option("--boundary-factor", a.remesh.boundary_factor,
                     "Cost factor F of moving a region-boundary vertex (the paper: 100)")
      ->check(finite_above(0))
      ->capture_default_str();
  approx->add_option("--boundary-weight", a.remesh.boundary_weight,
                     "Weight of the planes holding region-boundary vertices on their curve, "
                     "against 1 for a face plane (0: none)")
      ->check(finite_non_negative())
      ->capture_default_str();
  approx->add_option("--fit-rounds", a.remesh.fit_rounds,
                     "Rounds of fitting the remeshed vertices to the input after decimation (0: none)")
      ->check(between(0, 100))
      ->capture_default_str();
  approx->add_option("--fit-power", a.remesh.fit_power,
                     "The fit minimises the sum of distance^p: 2 least squares, higher weighs the "
                     "largest distances more")
      ->check(finite_above(2, 64, true))
      ->capture_default_str();
  approx->add_option("--remesh-variant", a.remesh_variant,
                     "default, or paper (F = 1/100/1000 of either end, QEM placement, no boundary "
                     "planes, no fitting; overrides --remesh-placement, --boundary-factor, --boundary-weight, "
                     "--fit-rounds and --fit-power)")
      ->check(CLI::IsMember({"default", "paper"}))
      ->capture_default_str();
  add_value(approx, "--error-samples", a.distance.samples,
                     "Points sampled per surface to measure the Hausdorff and RMS errors of "
                     "projected.ply and remeshed.ply against the input in report.json (0: skip)",
            between(0, 100000000));
  add_choice(approx, "--multiresolution", o.multiresolution.enabled,
             std::map<std::string, bool>{{"auto", true}, {"off", false}},
             "auto: a mesh of at least --coarse-above triangles is partitioned on a coarse copy "
             "(edge collapse) and the partition refined on the mesh; off: always on the mesh");
  add_value(approx, "--coarse-above", o.multiresolution.min_faces,
            "Triangles from which --multiresolution auto works on a coarse copy", at_least(1, std::numeric_limits<long long>::max()));
  add_value(approx, "--coarse-faces", o.multiresolution.coarse_faces,
            "Triangles of the coarse copy (about)", at_least(1000, std::numeric_limits<long long>::max()));
  add_value(approx, "--fine-iters", o.multiresolution.fine.max_iterations,
            "Lloyd iterations on the full mesh after the coarse copy (at most)", at_least(1));
  add_threads_option(approx, a.threads);
  approx->add_flag("-q,--quiet", a.quiet, "No progress or summary on stderr");

  return {approx, [args] { return run_approximate(*args); }};
}

}  // namespace hvsa::cli
