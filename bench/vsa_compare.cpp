// vsa_compare: hvsa's planar engine (L2,1 metric, default options) against
// CGAL 5.5's Variational_shape_approximation (L2,1 metric, hierarchical and
// incremental seeding, run to convergence) on the same meshes and the same k.
//
// Both tools see exactly the same triangles: the file is read once into a
// CGAL::Surface_mesh, and the hvsa::Mesh is built from it (vertex i = vertex
// index i, triangle i = face index i). The final energy of all three
// partitions is computed by one function of the face labels only
// (l21_energy_of_labels). Writes a Markdown report to stdout (and --output).
//
// This is the only translation unit of hvsa that sees CGAL's VSA.
#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Surface_mesh.h>
#include <CGAL/Variational_shape_approximation.h>
#include <CGAL/boost/graph/IO/polygon_mesh_io.h>
#include <CGAL/boost/graph/helpers.h>
#include <CGAL/version.h>
#include <sched.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <ctime>
#include <exception>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <limits>
#include <sstream>
#include <string>
#include <variant>
#include <vector>

#include "hvsa/hvsa.h"
#include "mesh/face_data.h"
#include "proxies/plane.h"
#include "text_file.h"

#ifndef HVSA_BENCH_CGAL_MESHES
#define HVSA_BENCH_CGAL_MESHES "data/cgal/data/meshes"
#endif
#ifndef HVSA_BENCH_SHARED_MESHES
#define HVSA_BENCH_SHARED_MESHES "../shared/data/meshes"
#endif
#ifndef HVSA_BENCH_COMPILER
#define HVSA_BENCH_COMPILER "unknown compiler"
#endif
#ifndef HVSA_BENCH_BUILD_TYPE
#define HVSA_BENCH_BUILD_TYPE "unknown"
#endif

namespace {

using Kernel = CGAL::Exact_predicates_inexact_constructions_kernel;
using SurfaceMesh = CGAL::Surface_mesh<Kernel::Point_3>;
using FaceIndex = SurfaceMesh::Face_index;
using VertexPointMap = boost::property_map<SurfaceMesh, boost::vertex_point_t>::type;
using Approximation = CGAL::Variational_shape_approximation<SurfaceMesh, VertexPointMap>;
using L21Metric = Approximation::Error_metric;  // L21_metric_plane_proxy (the default)
namespace VSA = CGAL::Surface_mesh_approximation;
using Clock = std::chrono::steady_clock;

double seconds_between(Clock::time_point a, Clock::time_point b) {
  return std::chrono::duration<double>(b - a).count();
}

std::string fmt(const char* format, double value) {
  char buffer[64];
  std::snprintf(buffer, sizeof buffer, format, value);
  return buffer;
}

double median(std::vector<double> v) {
  if (v.empty()) return 0.0;
  std::sort(v.begin(), v.end());
  const std::size_t n = v.size();
  return n % 2 ? v[n / 2] : 0.5 * (v[n / 2 - 1] + v[n / 2]);
}

// ---------------------------------------------------------------------------
// Configuration

struct RowSpec {
  std::string name;  // shown in the table
  std::string path;
  int k = 0;
};

struct Config {
  int repeat = 1;
  std::string output;
  std::string cgal_meshes = HVSA_BENCH_CGAL_MESHES;
  std::string shared_meshes = HVSA_BENCH_SHARED_MESHES;
  std::vector<RowSpec> rows;       // from --row; empty = the default rows
  std::vector<std::string> only;   // --only NAME filters the rows by name
  // CGAL's run_to_convergence(cvg_threshold, max_iterations, avg_interval).
  // cvg_threshold has no default in CGAL; 0.1 is what CGAL's own test suite
  // passes (test_vsa_class_interface.cpp); max_iterations = 100 and
  // avg_interval = 3 are the defaults of the function.
  double cgal_threshold = 0.1;
  std::size_t cgal_max_iterations = 100;
  std::size_t cgal_avg_interval = 3;
  std::size_t cgal_relaxations = 5;  // initialize_seeds' default number_of_relaxations
  std::vector<double> extra_thresholds;  // --extra-threshold: CGAL rerun with these
  std::string command;
};

std::vector<RowSpec> default_rows(const Config& c) {
  const std::string cg = c.cgal_meshes + "/", sh = c.shared_meshes + "/";
  return {
      {"fandisk", cg + "fandisk.off", 24},
      {"fandisk", cg + "fandisk.off", 150},
      {"mech-holes-shark", cg + "mech-holes-shark.off", 30},
      {"mech-holes-shark", cg + "mech-holes-shark.off", 200},
      {"rocker-arm", sh + "rocker-arm.off", 30},
      {"rocker-arm", sh + "rocker-arm.off", 200},
      {"bunny00", cg + "bunny00.off", 30},
      {"bunny00", cg + "bunny00.off", 200},
  };
}

void usage(std::ostream& out) {
  out << "usage: vsa_compare [--repeat N] [--output FILE] [--cgal-meshes DIR] [--shared-meshes DIR]\n"
         "                   [--row PATH:K]... [--only NAME]... [--cgal-threshold T]\n"
         "                   [--cgal-max-iterations N] [--cgal-avg-interval N]\n"
         "                   [--cgal-relaxations N] [--extra-threshold T]...\n"
         "  --repeat N           runs of each tool per row; the median time is reported (default 1)\n"
         "  --output FILE        also write the Markdown report to FILE\n"
         "  --row PATH:K         a row (repeatable); replaces the default rows\n"
         "  --only NAME          keep only rows whose mesh name is NAME (repeatable)\n"
         "  --cgal-threshold T   CGAL run_to_convergence threshold (default 0.1)\n"
         "  --extra-threshold T  also run both CGAL seedings with threshold T (repeatable);\n"
         "                       reported in a separate sensitivity table\n";
}

bool parse_args(int argc, char** argv, Config& c) {
  std::ostringstream command;
  for (int i = 0; i < argc; ++i) command << (i ? " " : "") << argv[i];
  c.command = command.str();
  for (int i = 1; i < argc; ++i) {
    const std::string a = argv[i];
    auto value = [&](std::string& out) {
      if (i + 1 >= argc) throw std::runtime_error("missing value after " + a);
      out = argv[++i];
    };
    std::string v;
    if (a == "--help" || a == "-h") {
      usage(std::cout);
      std::exit(0);
    } else if (a == "--repeat") {
      value(v);
      c.repeat = std::stoi(v);
      if (c.repeat < 1) throw std::runtime_error("--repeat must be >= 1");
    } else if (a == "--output") {
      value(c.output);
    } else if (a == "--cgal-meshes") {
      value(c.cgal_meshes);
    } else if (a == "--shared-meshes") {
      value(c.shared_meshes);
    } else if (a == "--row") {
      value(v);
      const auto colon = v.rfind(':');
      if (colon == std::string::npos) throw std::runtime_error("--row wants PATH:K, got " + v);
      RowSpec r;
      r.path = v.substr(0, colon);
      r.k = std::stoi(v.substr(colon + 1));
      r.name = std::filesystem::path(r.path).stem().string();
      c.rows.push_back(r);
    } else if (a == "--only") {
      value(v);
      c.only.push_back(v);
    } else if (a == "--cgal-threshold") {
      value(v);
      c.cgal_threshold = std::stod(v);
    } else if (a == "--extra-threshold") {
      value(v);
      c.extra_thresholds.push_back(std::stod(v));
    } else if (a == "--cgal-max-iterations") {
      value(v);
      c.cgal_max_iterations = std::stoul(v);
    } else if (a == "--cgal-avg-interval") {
      value(v);
      c.cgal_avg_interval = std::stoul(v);
    } else if (a == "--cgal-relaxations") {
      value(v);
      c.cgal_relaxations = std::stoul(v);
    } else {
      throw std::runtime_error("unknown argument " + a);
    }
  }
  if (c.rows.empty()) c.rows = default_rows(c);
  if (!c.only.empty()) {
    std::vector<RowSpec> kept;
    for (const auto& r : c.rows)
      if (std::find(c.only.begin(), c.only.end(), r.name) != c.only.end()) kept.push_back(r);
    c.rows = kept;
  }
  return true;
}

// ---------------------------------------------------------------------------
// The one energy function: L2,1 energy of a partition given by face labels.
// For each region, E = Σ_T |T| ||n_T − N||² with N the normalised area-weighted
// mean normal of the region, which is hvsa::plane_fit_energy_l21 of the
// region's moments. A label < 0 means "unlabelled" (counted, not summed).

struct PartitionEnergy {
  double energy = 0.0;
  int regions = 0;              // non-empty regions
  std::size_t unlabelled = 0;   // faces without a label
};

PartitionEnergy l21_energy_of_labels(const hvsa::FaceData& faces,
                                     const std::vector<std::int64_t>& labels) {
  PartitionEnergy out;
  std::int64_t max_label = -1;
  for (std::int64_t l : labels) max_label = std::max(max_label, l);
  std::vector<std::vector<int>> members(static_cast<std::size_t>(max_label + 1));
  for (std::size_t f = 0; f < labels.size(); ++f) {
    if (labels[f] < 0)
      ++out.unlabelled;
    else
      members[static_cast<std::size_t>(labels[f])].push_back(static_cast<int>(f));
  }
  for (const auto& region : members) {
    if (region.empty()) continue;
    ++out.regions;
    out.energy += hvsa::plane_fit_energy_l21(hvsa::plane_moments(faces, region));
  }
  return out;
}

// ---------------------------------------------------------------------------
// Meshes

hvsa::Mesh to_hvsa_mesh(const SurfaceMesh& sm) {
  hvsa::Mesh mesh;
  mesh.positions.reserve(sm.number_of_vertices());
  for (auto v : sm.vertices()) {
    if (static_cast<std::size_t>(v.idx()) != mesh.positions.size())
      throw std::runtime_error("vertex indices are not contiguous");
    const auto& p = sm.point(v);
    mesh.positions.emplace_back(CGAL::to_double(p.x()), CGAL::to_double(p.y()),
                                CGAL::to_double(p.z()));
  }
  mesh.triangles.reserve(sm.number_of_faces());
  for (FaceIndex f : sm.faces()) {
    if (static_cast<std::size_t>(f.idx()) != mesh.triangles.size())
      throw std::runtime_error("face indices are not contiguous");
    // Same corner order as CGAL's L21 metric: source(h), target(h), target(next(h)).
    const auto h = sm.halfedge(f);
    mesh.triangles.push_back({static_cast<int>(sm.source(h).idx()),
                              static_cast<int>(sm.target(h).idx()),
                              static_cast<int>(sm.target(sm.next(h)).idx())});
  }
  return mesh;
}

// ---------------------------------------------------------------------------
// Runs

struct ToolRun {
  double seconds = 0;           // whole algorithm
  double seconds_seeding = 0;   // seeding part (incl. setup)
  double seconds_iterate = 0;   // Lloyd part after seeding (hvsa: + teleports)
  int iterations = 0;           // Lloyd iterations after seeding
  bool converged = false;
  int proxies = 0;              // as reported by the tool
  double own_energy = 0;        // as reported by the tool
  int teleports = 0, teleports_tried = 0;  // hvsa only
  int non_planes = 0;                      // hvsa only: regions whose proxy is not a Plane
  std::vector<std::int64_t> labels;
};

ToolRun run_hvsa(const hvsa::Mesh& mesh, int k) {
  hvsa::Options options;  // all defaults but k, and planes only: this compares the planar engine
  options.proxies = k;
  options.primitives = hvsa::Primitives::only({hvsa::ProxyType::Plane});
  ToolRun r;
  const auto t0 = Clock::now();
  const hvsa::Result result = hvsa::approximate(mesh, options);
  const auto t1 = Clock::now();
  r.seconds = seconds_between(t0, t1);
  r.seconds_seeding = result.timings.setup + result.timings.seeding;
  r.seconds_iterate = result.timings.lloyd + result.timings.teleport;
  r.iterations = result.iterations;
  r.converged = result.converged;
  r.proxies = static_cast<int>(result.regions.size());
  r.own_energy = result.energy;
  r.teleports = result.teleports;
  r.teleports_tried = result.teleports_tried;
  for (const auto& region : result.regions)
    if (!std::holds_alternative<hvsa::Plane>(region.proxy)) ++r.non_planes;
  r.labels.assign(result.labels.begin(), result.labels.end());
  return r;
}

ToolRun run_cgal(SurfaceMesh& sm, VSA::Seeding_method method, int k, const Config& c) {
  ToolRun r;
  VertexPointMap vpmap = get(boost::vertex_point, sm);
  const auto t0 = Clock::now();
  // The metric's constructor computes the face normals and areas (what
  // hvsa::approximate does in its setup), so it is inside the timing.
  L21Metric metric(sm, vpmap);
  Approximation approx(sm, vpmap, metric);
  approx.initialize_seeds(CGAL::parameters::seeding_method(method)
                              .max_number_of_proxies(static_cast<std::size_t>(k))
                              .number_of_relaxations(c.cgal_relaxations));
  const auto t1 = Clock::now();
  // Exactly the loop of Variational_shape_approximation::run_to_convergence
  // (average the error over avg_interval runs, stop when its relative change
  // is below the threshold or after max_iterations runs), written out with the
  // public run()/compute_total_error() so that the runs can be counted.
  const std::size_t avg = std::max<std::size_t>(1, c.cgal_avg_interval);
  double previous = approx.compute_total_error();
  for (std::size_t done = 0; done < c.cgal_max_iterations; done += avg) {
    if (previous == 0.0) {
      r.converged = true;
      break;
    }
    double mean = 0.0;
    for (std::size_t i = 0; i < avg; ++i) {
      mean += approx.run();
      ++r.iterations;
    }
    mean /= static_cast<double>(avg);
    const double drop = std::abs((previous - mean) / previous);
    if (drop < c.cgal_threshold) {
      r.converged = true;
      break;
    }
    previous = mean;
  }
  const auto t2 = Clock::now();
  r.seconds = seconds_between(t0, t2);
  r.seconds_seeding = seconds_between(t0, t1);
  r.seconds_iterate = seconds_between(t1, t2);
  r.proxies = static_cast<int>(approx.number_of_proxies());
  r.own_energy = approx.compute_total_error();

  auto [proxy_of, created] = sm.add_property_map<FaceIndex, std::size_t>(
      "f:vsa_compare_proxy", std::numeric_limits<std::size_t>::max());
  if (!created) throw std::runtime_error("property f:vsa_compare_proxy already exists");
  approx.output(CGAL::parameters::face_proxy_map(proxy_of));
  r.labels.assign(sm.number_of_faces(), -1);
  for (FaceIndex f : sm.faces()) {
    const std::size_t p = proxy_of[f];
    r.labels[f.idx()] = p == std::numeric_limits<std::size_t>::max()
                            ? -1
                            : static_cast<std::int64_t>(p);
  }
  sm.remove_property_map(proxy_of);
  return r;
}

// A tool's result on one row over `repeat` runs.
struct ToolStats {
  bool ok = false;
  std::string error;
  double seconds = 0;  // median over the runs
  ToolRun run;         // the run with the lower-median time (its breakdown is reported)
  PartitionEnergy shared;  // the one energy function, on run.labels
  bool labels_stable = true;  // every repeat gave the same labels
};

template <typename RunOnce>
ToolStats measure(int repeat, const hvsa::FaceData& faces, RunOnce run_once) {
  ToolStats s;
  try {
    std::vector<ToolRun> runs;
    for (int i = 0; i < repeat; ++i) runs.push_back(run_once());
    std::vector<double> times;
    for (const auto& r : runs) times.push_back(r.seconds);
    s.seconds = median(times);
    for (const auto& r : runs) s.labels_stable = s.labels_stable && r.labels == runs[0].labels;
    std::vector<std::size_t> order(runs.size());
    for (std::size_t i = 0; i < order.size(); ++i) order[i] = i;
    std::sort(order.begin(), order.end(),
              [&](std::size_t a, std::size_t b) { return runs[a].seconds < runs[b].seconds; });
    s.run = std::move(runs[order[(order.size() - 1) / 2]]);
    s.shared = l21_energy_of_labels(faces, s.run.labels);
    s.ok = true;
  } catch (const std::exception& e) {
    s.error = e.what();
  }
  return s;
}

struct ExtraRun {
  double threshold = 0;
  ToolStats hier, incr;
};

struct Row {
  RowSpec spec;
  std::string skipped;  // non-empty: why the row was not run
  std::size_t faces = 0;
  ToolStats hvsa, hier, incr;
  std::vector<ExtraRun> extra;  // CGAL with other convergence thresholds
};

// "yes", "no: ..." or "n/a" for hvsa against CGAL-incr (energy) and CGAL-hier (time).
std::string goal_cell(const ToolStats& hvsa, const ToolStats& hier, const ToolStats& incr) {
  if (!hvsa.ok || !hier.ok || !incr.ok || !(incr.shared.energy > 0) || !(hier.seconds > 0))
    return "n/a";
  const double e_ratio = hvsa.shared.energy / incr.shared.energy;
  const double t_ratio = hvsa.seconds / hier.seconds;
  const bool energy_met = hvsa.shared.energy <= incr.shared.energy;
  const bool time_met = hvsa.seconds <= 0.5 * hier.seconds;
  if (energy_met && time_met) return "yes";
  std::string cell = "no:";
  if (!energy_met) cell += " energy +" + fmt("%.1f", (e_ratio - 1.0) * 100.0) + "%";
  if (!energy_met && !time_met) cell += ",";
  if (!time_met) cell += " time " + fmt("%.2f", t_ratio) + "× (> 0.5×)";
  return cell;
}

// ---------------------------------------------------------------------------
// Report

std::string machine_cpu() {
  std::ifstream in("/proc/cpuinfo");
  std::string line;
  while (std::getline(in, line)) {
    if (line.rfind("model name", 0) == 0) {
      const auto colon = line.find(':');
      if (colon != std::string::npos) {
        std::string v = line.substr(colon + 1);
        v.erase(0, v.find_first_not_of(" \t"));
        return v;
      }
    }
  }
  return "unknown";
}

int machine_nproc() {
  cpu_set_t set;
  CPU_ZERO(&set);
  if (sched_getaffinity(0, sizeof set, &set) == 0) return CPU_COUNT(&set);
  return -1;
}

std::string utc_now() {
  const std::time_t t = std::time(nullptr);
  char buffer[64];
  std::strftime(buffer, sizeof buffer, "%Y-%m-%d %H:%M:%S UTC", std::gmtime(&t));
  return buffer;
}

std::string energy_cell(const ToolStats& s, int k) {
  if (!s.ok) return "error: " + s.error;
  std::string cell = fmt("%.6g", s.shared.energy);
  if (s.run.proxies != k) cell += " (" + std::to_string(s.run.proxies) + " proxies)";
  return cell;
}

std::string report(const Config& c, const std::vector<Row>& rows) {
  std::ostringstream o;
  o << "## Planar engine vs CGAL Surface_mesh_approximation\n\n";
  o << "- Machine: " << machine_nproc() << " CPUs (nproc), " << machine_cpu() << "\n";
  o << "- Date: " << utc_now() << "\n";
  o << "- Compiler: " << HVSA_BENCH_COMPILER << ", build type " << HVSA_BENCH_BUILD_TYPE
    << "; CGAL " << CGAL_VERSION_STR << " (Sequential_tag, Epick kernel, CGAL::Surface_mesh)\n";
  o << "- Command: `" << c.command << "`\n";
  o << "- Runs per tool and row: " << c.repeat << " (median time reported)\n\n";

  o << "Setup. Each mesh is read once with `CGAL::IO::read_polygon_mesh` into a "
       "`CGAL::Surface_mesh`; the `hvsa::Mesh` is built from it (same vertices, same "
       "triangles, same corner order), so both tools see the same mesh. Metric L2,1 for all.\n\n"
       "- **hvsa**: `hvsa::approximate(mesh, opts)` with `opts.proxies = k` and "
       "`opts.primitives = {plane only}` (this compares the planar engine), every other option "
       "default (hierarchical seeding, "
    << hvsa::Options{}.relaxations << " relaxations per round, tolerance " << hvsa::Options{}.planar.tolerance
    << ", patience " << hvsa::Options{}.planar.patience << ", up to " << hvsa::Options{}.planar.max_iterations
    << " iterations, teleports up to k, each judged after " << hvsa::Options{}.planar.teleport_iterations
    << " iterations).\n"
       "- **CGAL-hier / CGAL-incr**: `L21_metric_plane_proxy` + `Variational_shape_approximation`, "
       "`initialize_seeds(seeding_method(HIERARCHICAL or INCREMENTAL).max_number_of_proxies(k)`"
       ".number_of_relaxations("
    << c.cgal_relaxations
    << "))` (5 is CGAL's default), then the loop of `run_to_convergence(" << c.cgal_threshold << ", "
    << c.cgal_max_iterations << ", " << c.cgal_avg_interval
    << ")`: `run()` " << c.cgal_avg_interval
    << " times, stop when the relative change of the averaged error is below the threshold. "
       "CGAL has no default threshold; "
       "0.1 is the value its own test suite uses, 100 and 3 are the function's defaults. The loop "
       "is written out in the bench with the public `run()`/`compute_total_error()` to count the "
       "runs; it does exactly what `run_to_convergence` does. No teleportation (CGAL does not "
       "teleport unless asked). Labels come from `output(face_proxy_map(...))`.\n"
       "- **Energy**: one function of the face labels for all three: per region Σ_T |T| "
       "‖n_T − N‖², N = normalised area-weighted mean normal "
       "(`plane_fit_energy_l21(plane_moments(face_data, region))`), summed over regions. "
       "\"(n proxies)\" after an energy: the tool produced n ≠ k proxies.\n"
       "- **Time**: steady_clock from just before the algorithm objects are constructed (hvsa: the "
       "`approximate` call; CGAL: the metric, whose constructor computes normals and areas, and "
       "the VSA object) to the end of convergence; reading the mesh is excluded.\n"
       "- **hvsa µs/face/iter** = (timings.lloyd + timings.teleport) · 10⁶ / (faces · "
       "Result::iterations).\n"
       "- **Goal met**: hvsa energy ≤ CGAL-incr energy AND hvsa time ≤ 0.5 × CGAL-hier time.\n\n";

  o << "| mesh | faces | k | hvsa energy | CGAL-hier energy | CGAL-incr energy | hvsa/CGAL-incr "
       "energy | hvsa s | CGAL-hier s | CGAL-incr s | hvsa/CGAL-hier time | hvsa µs/face/iter | "
       "goal met |\n";
  o << "|---|---:|---:|---:|---:|---:|---:|---:|---:|---:|---:|---:|---|\n";
  for (const Row& r : rows) {
    if (!r.skipped.empty()) {
      o << "| " << r.spec.name << " | – | " << r.spec.k << " | " << r.skipped
        << " | | | | | | | | | skipped |\n";
      continue;
    }
    const int k = r.spec.k;
    o << "| " << r.spec.name << " | " << r.faces << " | " << k << " | " << energy_cell(r.hvsa, k)
      << " | " << energy_cell(r.hier, k) << " | " << energy_cell(r.incr, k) << " | ";
    const bool e_ok = r.hvsa.ok && r.incr.ok && r.incr.shared.energy > 0;
    const double e_ratio = e_ok ? r.hvsa.shared.energy / r.incr.shared.energy : 0.0;
    o << (e_ok ? fmt("%.3f", e_ratio) : std::string("–")) << " | ";
    o << (r.hvsa.ok ? fmt("%.3f", r.hvsa.seconds) : std::string("–")) << " | "
      << (r.hier.ok ? fmt("%.3f", r.hier.seconds) : std::string("–")) << " | "
      << (r.incr.ok ? fmt("%.3f", r.incr.seconds) : std::string("–")) << " | ";
    const bool t_ok = r.hvsa.ok && r.hier.ok && r.hier.seconds > 0;
    const double t_ratio = t_ok ? r.hvsa.seconds / r.hier.seconds : 0.0;
    o << (t_ok ? fmt("%.3f", t_ratio) : std::string("–")) << " | ";
    if (r.hvsa.ok && r.hvsa.run.iterations > 0)
      o << fmt("%.3f", r.hvsa.run.seconds_iterate * 1e6 /
                           (static_cast<double>(r.faces) * r.hvsa.run.iterations));
    else
      o << "–";
    o << " | " << goal_cell(r.hvsa, r.hier, r.incr) << " |\n";
  }

  o << "\nDetails. Proxies: produced by the tool / non-empty regions in its labels. Iterations: "
       "Lloyd iterations after seeding (hvsa: Result::iterations, including the runs inside "
       "teleports; CGAL: `run()` calls in the convergence loop). Seeding s includes setup. "
       "CGAL µs/face/iter = convergence-loop seconds · 10⁶ / (faces · runs).\n\n";
  o << "| mesh | k | proxies hvsa | proxies hier | proxies incr | hvsa iters (teleports kept/tried) "
       "| hvsa seeding s | hvsa lloyd+teleport s | hier iters | hier seeding s | hier converge s "
       "| hier µs/face/iter | incr iters | incr seeding s | incr converge s | incr µs/face/iter |\n";
  o << "|---|---:|---:|---:|---:|---:|---:|---:|---:|---:|---:|---:|---:|---:|---:|---:|\n";
  auto proxies = [](const ToolStats& s) {
    return s.ok ? std::to_string(s.run.proxies) + " / " + std::to_string(s.shared.regions)
                : std::string("–");
  };
  for (const Row& r : rows) {
    if (!r.skipped.empty()) continue;
    o << "| " << r.spec.name << " | " << r.spec.k << " | " << proxies(r.hvsa) << " | "
      << proxies(r.hier) << " | " << proxies(r.incr) << " | ";
    if (r.hvsa.ok)
      o << r.hvsa.run.iterations << " (" << r.hvsa.run.teleports << "/"
        << r.hvsa.run.teleports_tried << ") | " << fmt("%.3f", r.hvsa.run.seconds_seeding)
        << " | " << fmt("%.3f", r.hvsa.run.seconds_iterate) << " | ";
    else
      o << "– | – | – | ";
    for (const ToolStats* s : {&r.hier, &r.incr}) {
      if (s->ok && s->run.iterations > 0)
        o << s->run.iterations << (s->run.converged ? "" : " (not converged)") << " | "
          << fmt("%.3f", s->run.seconds_seeding) << " | " << fmt("%.3f", s->run.seconds_iterate)
          << " | "
          << fmt("%.3f", s->run.seconds_iterate * 1e6 /
                             (static_cast<double>(r.faces) * s->run.iterations))
          << " | ";
      else
        o << "– | – | – | – | ";
    }
    o << "\n";
  }

  if (!c.extra_thresholds.empty()) {
    o << "\nSensitivity to CGAL's convergence threshold: both CGAL seedings rerun with "
         "`run_to_convergence(T, "
      << c.cgal_max_iterations << ", " << c.cgal_avg_interval
      << ")`; hvsa's numbers are those of the main table.\n\n";
    o << "| mesh | k | T | CGAL-hier energy | hier iters | CGAL-hier s | CGAL-incr energy | incr iters "
         "| CGAL-incr s | hvsa/CGAL-incr energy | hvsa/CGAL-hier time | goal met |\n";
    o << "|---|---:|---:|---:|---:|---:|---:|---:|---:|---:|---:|---|\n";
    auto iters = [](const ToolStats& s) {
      return s.ok ? std::to_string(s.run.iterations) + (s.run.converged ? "" : " (cap)")
                  : std::string("–");
    };
    auto secs = [](const ToolStats& s) { return s.ok ? fmt("%.3f", s.seconds) : std::string("–"); };
    for (const Row& r : rows) {
      if (!r.skipped.empty()) continue;
      for (const ExtraRun& x : r.extra) {
        o << "| " << r.spec.name << " | " << r.spec.k << " | " << fmt("%g", x.threshold) << " | "
          << energy_cell(x.hier, r.spec.k) << " | " << iters(x.hier) << " | " << secs(x.hier)
          << " | " << energy_cell(x.incr, r.spec.k) << " | " << iters(x.incr) << " | "
          << secs(x.incr) << " | ";
        o << (r.hvsa.ok && x.incr.ok && x.incr.shared.energy > 0
                  ? fmt("%.3f", r.hvsa.shared.energy / x.incr.shared.energy)
                  : std::string("–"))
          << " | "
          << (r.hvsa.ok && x.hier.ok && x.hier.seconds > 0
                  ? fmt("%.3f", r.hvsa.seconds / x.hier.seconds)
                  : std::string("–"))
          << " | " << goal_cell(r.hvsa, x.hier, x.incr) << " |\n";
      }
    }
  }

  // Notes computed from the data.
  std::vector<std::string> notes;
  for (const Row& r : rows) {
    const std::string where = r.spec.name + " k=" + std::to_string(r.spec.k);
    if (!r.skipped.empty()) {
      notes.push_back(where + ": skipped (" + r.skipped + ").");
      continue;
    }
    const std::pair<const char*, const ToolStats*> tools[] = {
        {"hvsa", &r.hvsa}, {"CGAL-hier", &r.hier}, {"CGAL-incr", &r.incr}};
    for (const auto& [name, s] : tools) {
      if (!s->ok) {
        notes.push_back(where + ": " + name + " failed: " + s->error);
        continue;
      }
      if (s->run.proxies != r.spec.k)
        notes.push_back(where + ": " + name + " produced " + std::to_string(s->run.proxies) +
                        " proxies instead of " + std::to_string(r.spec.k) + ".");
      if (s->shared.regions != s->run.proxies)
        notes.push_back(where + ": " + name + " has " + std::to_string(s->shared.regions) +
                        " non-empty regions for " + std::to_string(s->run.proxies) + " proxies.");
      if (s->shared.unlabelled)
        notes.push_back(where + ": " + name + " left " + std::to_string(s->shared.unlabelled) +
                        " faces unlabelled.");
      if (!s->run.converged)
        notes.push_back(where + ": " + name + " stopped at its iteration cap, not converged.");
      if (s->run.non_planes)
        notes.push_back(where + ": " + name + " has " + std::to_string(s->run.non_planes) +
                        " non-plane regions.");
      if (!s->labels_stable)
        notes.push_back(where + ": " + name + " gave different labels in different repeats.");
      const double rel = std::abs(s->run.own_energy - s->shared.energy) /
                         std::max(1e-300, std::abs(s->shared.energy));
      if (rel > 1e-6)
        notes.push_back(where + ": " + name + "'s own energy " + fmt("%.6g", s->run.own_energy) +
                        " differs from the shared function's " + fmt("%.6g", s->shared.energy) +
                        " (relative " + fmt("%.2g", rel) + ").");
    }
  }
  o << "\nNotes (generated):\n\n";
  if (notes.empty()) o << "- none: every tool produced k proxies, converged, and its own energy "
                          "agrees with the shared function to 1e-6.\n";
  for (const auto& n : notes) o << "- " << n << "\n";
  return o.str();
}

}  // namespace

int main(int argc, char** argv) {
  Config config;
  try {
    parse_args(argc, argv, config);
  } catch (const std::exception& e) {
    std::cerr << "vsa_compare: " << e.what() << "\n";
    usage(std::cerr);
    return 2;
  }

  std::vector<Row> rows;
  for (const RowSpec& spec : config.rows) {
    Row row;
    row.spec = spec;
    if (!std::filesystem::exists(spec.path)) {
      std::cerr << "missing: " << spec.path << std::endl;
      row.skipped = "missing: " + spec.path;
      rows.push_back(row);
      continue;
    }
    SurfaceMesh sm;
    hvsa::Mesh mesh;
    hvsa::FaceData faces;
    try {
      if (!CGAL::IO::read_polygon_mesh(spec.path, sm))
        throw std::runtime_error("CGAL::IO::read_polygon_mesh failed");
      if (!CGAL::is_triangle_mesh(sm)) throw std::runtime_error("not a triangle mesh");
      if (sm.has_garbage()) sm.collect_garbage();
      mesh = to_hvsa_mesh(sm);
      faces = hvsa::compute_face_data(mesh);
    } catch (const std::exception& e) {
      std::cerr << "unreadable: " << spec.path << ": " << e.what() << std::endl;
      row.skipped = "unreadable: " + spec.path + " (" + e.what() + ")";
      rows.push_back(row);
      continue;
    }
    row.faces = mesh.num_faces();
    std::cerr << "== " << spec.name << " (" << row.faces << " faces) k=" << spec.k << std::endl;

    row.hvsa = measure(config.repeat, faces, [&] { return run_hvsa(mesh, spec.k); });
    std::cerr << "   hvsa      E=" << row.hvsa.shared.energy << " t=" << row.hvsa.seconds
              << "s proxies=" << row.hvsa.run.proxies << " iters=" << row.hvsa.run.iterations
              << (row.hvsa.ok ? "" : " error: " + row.hvsa.error) << std::endl;
    row.hier = measure(config.repeat, faces,
                       [&] { return run_cgal(sm, VSA::HIERARCHICAL, spec.k, config); });
    std::cerr << "   CGAL-hier E=" << row.hier.shared.energy << " t=" << row.hier.seconds
              << "s proxies=" << row.hier.run.proxies << " iters=" << row.hier.run.iterations
              << (row.hier.ok ? "" : " error: " + row.hier.error) << std::endl;
    row.incr = measure(config.repeat, faces,
                       [&] { return run_cgal(sm, VSA::INCREMENTAL, spec.k, config); });
    std::cerr << "   CGAL-incr E=" << row.incr.shared.energy << " t=" << row.incr.seconds
              << "s proxies=" << row.incr.run.proxies << " iters=" << row.incr.run.iterations
              << (row.incr.ok ? "" : " error: " + row.incr.error) << std::endl;
    for (double threshold : config.extra_thresholds) {
      Config other = config;
      other.cgal_threshold = threshold;
      ExtraRun x;
      x.threshold = threshold;
      x.hier = measure(config.repeat, faces,
                       [&] { return run_cgal(sm, VSA::HIERARCHICAL, spec.k, other); });
      x.incr = measure(config.repeat, faces,
                       [&] { return run_cgal(sm, VSA::INCREMENTAL, spec.k, other); });
      std::cerr << "   T=" << threshold << ": CGAL-hier E=" << x.hier.shared.energy
                << " t=" << x.hier.seconds << "s iters=" << x.hier.run.iterations
                << "; CGAL-incr E=" << x.incr.shared.energy << " t=" << x.incr.seconds
                << "s iters=" << x.incr.run.iterations << std::endl;
      row.extra.push_back(std::move(x));
    }
    rows.push_back(std::move(row));
  }

  const std::string text = report(config, rows);
  std::cout << text << std::flush;
  if (!config.output.empty()) {
    try {
      bench::write_text_file(config.output, text);
    } catch (const std::exception& e) {
      std::cerr << "vsa_compare: " << e.what() << "\n";
      return 1;
    }
  }
  return 0;
}
