// The paper's comparisons (§4, Fig. 2, 3, 9): segment, remesh, and measure
// each coarse mesh and each vertex projection against the input, beside the
// best plain QEM of qem_baselines.h stopped at exactly the remesher's
// triangle count (the variant with the lowest Hausdorff error per row).
//
//   remesh_compare [--output FILE.md] [--variants] [--no-crosscheck]  the main table
//   remesh_compare --heldout [--output FILE.md] [--no-crosscheck]     held-out meshes
//   remesh_compare --scale [--output FILE.md]                         the scale ladder
//
// `--variants` also compares the remesher's choices (decimate the input or the
// projected mesh, QEM optimum or on-proxy placement, cost, F), which is how
// the defaults were chosen. In the main and held-out tables every Hausdorff
// error (remesh and QEM alike) is also measured with CGAL's bounded-error
// distance and the larger value reported, unless `--no-crosscheck`; the scale
// table uses the sampled distance only.
#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <map>
#include <sstream>
#include <string>
#include <type_traits>
#include <vector>

#include "hvsa/approximate.h"
#include "hvsa/distance.h"
#include "hvsa/io.h"
#include "hvsa/projection.h"
#include "hvsa/remesh.h"
#include "cgal_vsa_mesh.h"
#include "ladder.h"
#include "qem_baselines.h"

namespace {

using Clock = std::chrono::steady_clock;

double since(Clock::time_point t) { return std::chrono::duration<double>(Clock::now() - t).count(); }

std::string find(const std::string& name) {
  for (const std::string& dir :
       {std::string(HVSA_BENCH_SHARED_MESHES), std::string(HVSA_BENCH_CGAL_MESHES)}) {
    const auto p = std::filesystem::path(dir) / name;
    if (std::filesystem::exists(p)) return p.string();
  }
  return "";
}

std::string fmt(double v, const char* f = "%.4g") {
  if (std::isnan(v)) return "n/a";
  char b[64];
  std::snprintf(b, sizeof b, f, v);
  return b;
}

std::string pct(double v) { return fmt(v, "%.3f"); }
std::string ratio(double v) { return fmt(v, "%.2f"); }

double geo_mean(const std::vector<double>& v) {
  double s = 0;
  int n = 0;
  for (double x : v)
    if (x > 0 && std::isfinite(x)) {
      s += std::log(x);
      ++n;
    }
  return n ? std::exp(s / n) : std::nan("");
}

const char* met(bool ok) { return ok ? "met" : "not met"; }

/// The remesher's defaults in words.
std::string defaults_note(const hvsa::RemeshOptions& o) {
  std::ostringstream n;
  n << ": decimate the " << (o.source == hvsa::RemeshSource::Input ? "input" : "projected") << " mesh, "
    << (o.placement == hvsa::RemeshPlacement::Quadric ? "quadric" : "on-proxy") << " placement, F = "
    << o.boundary_factor << " on boundaries, boundary planes weight " << o.boundary_weight << ", anchors "
    << (o.pin_anchors ? "pinned" : "free") << ", boundary vertices " << (o.pin_boundaries ? "pinned" : "free")
    << ", " << o.fit_rounds << " fit rounds of power " << o.fit_power;
  return n.str();
}

/// The remesher's choices compared by `--variants`: each one change from the
/// defaults, and the paper's setting.
std::vector<std::pair<std::string, hvsa::RemeshOptions>> remesh_variants(std::size_t faces) {
  std::vector<std::pair<std::string, hvsa::RemeshOptions>> v;
  auto add = [&](std::string name, auto change) {
    hvsa::RemeshOptions o;
    o.target_faces = faces;
    change(o);
    v.emplace_back(std::move(name), o);
  };
  add("defaults", [](hvsa::RemeshOptions&) {});
  add("no fit", [](hvsa::RemeshOptions& o) { o.fit_rounds = 0; });
  add("fit by least squares (power 2)", [](hvsa::RemeshOptions& o) { o.fit_power = 2; });
  add("boundary planes, weight 1", [](hvsa::RemeshOptions& o) { o.boundary_weight = 1; });
  add("anchors free", [](hvsa::RemeshOptions& o) { o.pin_anchors = false; });
  add("boundary vertices pinned", [](hvsa::RemeshOptions& o) { o.pin_boundaries = true; });
  add("placement on the proxies", [](hvsa::RemeshOptions& o) { o.placement = hvsa::RemeshPlacement::OnProxies; });
  add("decimate the projected mesh", [](hvsa::RemeshOptions& o) { o.source = hvsa::RemeshSource::Projected; });
  add("F = 100 on boundaries", [](hvsa::RemeshOptions& o) { o.boundary_factor = 100; });
  v.emplace_back("the paper's (F 1/100/1000 of either end, pinned, no fit)", hvsa::RemeshOptions::paper(faces));
  return v;
}

hvsa::Result segment(const hvsa::Mesh& mesh, bool hybrid, int k, hvsa::Metric metric, double& seconds) {
  hvsa::Options o;
  o.proxies = k;
  o.metric = metric;
  if (!hybrid) o.primitives = hvsa::Primitives::only({hvsa::ProxyType::Plane});
  const auto t = Clock::now();
  hvsa::Result r = hvsa::approximate(mesh, o);
  seconds = since(t);
  return r;
}

const char* metric_name(hvsa::Metric m) { return m == hvsa::Metric::L21 ? "L2,1" : "L2"; }

/// The best plain QEM per triangle count of one mesh, computed once.
class QemCache {
 public:
  QemCache(const hvsa::Mesh& mesh, bool crosscheck, std::vector<std::string> only = {})
      : mesh_(&mesh), crosscheck_(crosscheck), only_(std::move(only)) {}
  /// nullptr when no variant could be measured.
  const bench::MeasuredVariant* best(std::size_t faces) {
    auto it = cache_.find(faces);
    if (it == cache_.end()) {
      auto measured = bench::measure_variants(*mesh_, bench::run_qem_variants(*mesh_, faces, 3, only_),
                                              crosscheck_);
      it = cache_.emplace(faces, std::move(measured)).first;
      for (const auto& v : it->second)
        std::fprintf(stderr, "    QEM %-17s %zu tris, H %.3f%%, RMS %.3f%%, %.3f s\n",
                     v.variant.name.c_str(), v.variant.faces, v.error.reported_hausdorff(),
                     v.error.rms, v.variant.seconds);
    }
    const int b = bench::best_by_hausdorff(it->second);
    return b < 0 ? nullptr : &it->second[std::size_t(b)];
  }

 private:
  const hvsa::Mesh* mesh_;
  bool crosscheck_;
  std::vector<std::string> only_;
  std::map<std::size_t, std::vector<bench::MeasuredVariant>> cache_;
};

/// One remeshed row against the best QEM at its count.
struct Row {
  std::string mesh, method;
  int k = 0;
  std::size_t triangles = 0;
  bench::QemError error, projection;
  double segment_s = 0, remesh_s = 0;
  std::string qem_name = "n/a";
  std::size_t qem_faces = 0;
  bench::QemError qem = {std::nan(""), std::nan("")};  // no QEM measured: ratios NaN
  double qem_s = std::nan("");
  double h_ratio() const { return error.reported_hausdorff() / qem.reported_hausdorff(); }
  double rms_ratio() const { return error.rms / qem.rms; }
  double t_ratio() const { return remesh_s / qem_s; }
};

/// Segments, projects, remeshes to `target` and compares with the best QEM.
Row run_row(const std::string& name, const hvsa::Mesh& mesh, bool hybrid, int k, hvsa::Metric metric,
            std::size_t target, QemCache& qem, bool crosscheck, hvsa::Result* keep = nullptr) {
  Row row;
  row.mesh = name;
  row.method = std::string(hybrid ? "hybrid " : "planar ") + metric_name(metric);
  row.k = k;
  const hvsa::Result r = segment(mesh, hybrid, k, metric, row.segment_s);
  row.projection = bench::measure_error(mesh, hvsa::project_vertices(mesh, r), false);
  hvsa::RemeshOptions ro;
  ro.target_faces = target;
  const auto t = Clock::now();
  const hvsa::RemeshResult rm = hvsa::remesh(mesh, r, ro);
  row.remesh_s = since(t);
  row.triangles = rm.mesh.num_faces();
  row.error = bench::measure_error(mesh, rm.mesh, crosscheck);
  std::fprintf(stderr, "%s %s k=%d: %zu tris, H %.3f%%, RMS %.3f%%, segment %.2f s, remesh %.2f s\n",
               name.c_str(), row.method.c_str(), k, row.triangles, row.error.reported_hausdorff(),
               row.error.rms, row.segment_s, row.remesh_s);
  if (const bench::MeasuredVariant* b = qem.best(row.triangles)) {
    row.qem_name = b->variant.name;
    row.qem_faces = b->variant.faces;
    row.qem = b->error;
    row.qem_s = b->variant.seconds;
  }
  if (keep) *keep = r;
  return row;
}

std::string header_columns() {
  return "| mesh | method | k | triangles | H % | RMS % | best QEM | QEM triangles | QEM H % | QEM RMS % "
         "| H ratio | RMS ratio | remesh s | QEM s | time ratio | goal met | projection H % | "
         "projection RMS % | segment s |\n"
         "|---|---|---:|---:|---:|---:|---|---:|---:|---:|---:|---:|---:|---:|---:|---|---:|---:|---:|\n";
}

std::string row_line(const Row& r, const std::string& goal) {
  std::ostringstream s;
  s << "| " << r.mesh << " | " << r.method << " | " << r.k << " | " << r.triangles << " | "
    << pct(r.error.reported_hausdorff()) << " | " << pct(r.error.rms) << " | " << r.qem_name << " | "
    << r.qem_faces << " | " << pct(r.qem.reported_hausdorff()) << " | " << pct(r.qem.rms) << " | "
    << ratio(r.h_ratio()) << " | " << ratio(r.rms_ratio()) << " | " << fmt(r.remesh_s, "%.2f") << " | "
    << fmt(r.qem_s, "%.3f") << " | " << fmt(r.t_ratio(), "%.1f") << " | " << goal << " | "
    << pct(r.projection.hausdorff) << " | " << pct(r.projection.rms) << " | "
    << fmt(r.segment_s, "%.2f") << " |\n";
  return s.str();
}

std::string missing_line(const std::string& file, const char* where = "../shared or data/cgal") {
  return "| " + file + " | not found (" + where + ") | | | | | | | | | | | | | | | | | |\n";
}

std::string errors_note(bool crosscheck) {
  return std::string(
             "Errors against the input in % of its bounding-box diagonal: Hausdorff (H) and RMS from "
             "`hvsa::measure_distance` (200k area samples per side plus vertices and edge midpoints)") +
         (crosscheck ? "; H is the larger of that and CGAL's `bounded_error_symmetric_Hausdorff_distance` "
                       "(bound 1e-4 of the diagonal)"
                     : "") +
         ". Best QEM: of CGAL 5.5's edge_collapse under the Garland–Heckbert plane, probabilistic "
         "plane and triangle policies and Lindstrom–Turk, each without and with "
         "Bounded_normal_change_filter, and `hvsa simplify`, the one with the lowest H, stopped at "
         "the remesher's triangle count; QEM s is its median of 3 runs of the edge_collapse call "
         "alone (for hvsa simplify the whole call), remesh s one run of `hvsa::remesh`. Ratios are "
         "remesh / best QEM.";
}

/// The goal of a main-table row: H ratio <= 1, RMS ratio <= 1.25, time ratio <= 2.
std::string main_goal(const Row& r) {
  std::string failed;
  const auto add = [&](const std::string& s) { failed += (failed.empty() ? "" : ", ") + s; };
  if (!(r.h_ratio() <= 1.0)) add("H");
  if (!(r.rms_ratio() <= 1.25)) add("RMS");
  if (!(r.t_ratio() <= 2.0)) add("time");
  return failed.empty() ? "yes" : "no (" + failed + ")";
}

struct Case {
  std::string file;
  std::size_t faces;                        // remeshing target
  std::vector<std::pair<bool, int>> runs;  // (hybrid, k), each under L2,1 and L2
};

std::string main_table(bool variants, bool crosscheck) {
  const std::vector<Case> cases = {
      {"rocker-arm.off", 500, {{false, 150}, {false, 75}, {false, 30}, {true, 30}}},
      {"fandisk.off", 168, {{true, 24}}},
      {"mech-holes-shark.off", 500, {{true, 30}}},
      {"anchor_dense.off", 500, {{true, 30}}},
      {"couplingdown.off", 500, {{true, 30}}},
  };
  const hvsa::RemeshOptions defaults;
  std::ostringstream md, var, cgal;
  md << errors_note(crosscheck)
     << " Segmentations under L2,1 (the paper's default) and L2, remeshing with the defaults "
        "(`hvsa::RemeshOptions{}` with target_faces"
     << defaults_note(defaults)
     << "). Goal per row: H ratio ≤ 1.0, RMS ratio ≤ 1.25, time ratio ≤ 2.\n\n"
     << header_columns();
  var << "Each variant changes one choice of the defaults (the last is the paper's setting); errors in % "
         "of the diagonal from `hvsa::measure_distance`, L2,1 segmentations.\n\n"
      << "| mesh | proxies | variant | triangles | H % | RMS % | remesh s |\n|---|---|---|---:|---:|---:|---:|\n";
  cgal << "| mesh | method | k | triangles | H % | RMS % | seconds |\n|---|---|---:|---:|---:|---:|---:|\n";
  std::vector<double> h_ratios, rms_ratios;
  int goal_rows = 0, goal_met = 0;
  for (const Case& c : cases) {
    const std::string path = find(c.file);
    if (path.empty()) {
      md << missing_line(c.file);
      cgal << "| " << c.file << " | not found | | | | | |\n";
      std::fprintf(stderr, "remesh_compare: %s not found, skipped\n", c.file.c_str());
      continue;
    }
    const hvsa::Mesh mesh = hvsa::read_mesh(path);
    const double diag = hvsa::bounding_box_diagonal(mesh);
    QemCache qem(mesh, crosscheck);
    // The L2,1 segmentations at the case's smallest k, remeshed again below
    // to the triangle count of CGAL's VSA mesh.
    std::vector<std::pair<std::string, hvsa::Result>> smallest;
    for (const auto metric : {hvsa::Metric::L21, hvsa::Metric::L2})
      for (const auto& [hybrid, k] : c.runs) {
        hvsa::Result r;
        const Row row = run_row(c.file, mesh, hybrid, k, metric, c.faces, qem, crosscheck, &r);
        const std::string goal = main_goal(row);
        md << row_line(row, hybrid ? goal : "(planar, not a goal row)");
        if (hybrid) {
          h_ratios.push_back(row.h_ratio());
          rms_ratios.push_back(row.rms_ratio());
          ++goal_rows;
          goal_met += goal == "yes";
        }
        if (metric == hvsa::Metric::L21 && k == c.runs.back().second)
          smallest.emplace_back(hybrid ? "hybrid L2,1" : "planar L2,1", r);
        if (!variants) continue;
        // The variants matter where the proxies fit; L2,1 as in the paper.
        if ((!hybrid && k != 150) || metric != hvsa::Metric::L21) continue;
        for (const auto& [name, vo] : remesh_variants(c.faces)) {
          const auto tv = Clock::now();
          const hvsa::RemeshResult v = hvsa::remesh(mesh, r, vo);
          const double vs = since(tv);
          const hvsa::DistanceReport ve = hvsa::measure_distance(mesh, v.mesh);
          var << "| " << c.file << " | " << (hybrid ? "hybrid " : "planar ") << k << " | " << name << " | "
              << v.mesh.num_faces() << " | " << pct(100 * ve.hausdorff / diag) << " | " << pct(100 * ve.rms / diag)
              << " | " << fmt(vs, "%.2f") << " |\n";
        }
      }
    // CGAL's planar VSA mesh at the smallest k of the case, the smallest-k
    // L2,1 segmentations remeshed to its count, and the best QEM there.
    const int k = c.runs.back().second;
    const auto tc = Clock::now();
    const hvsa::Mesh cg = bench::cgal_vsa_mesh(path, k);
    const double cg_s = since(tc);
    if (cg.num_faces() == 0) {
      cgal << "| " << c.file << " | CGAL VSA L2,1 mesh | " << k << " | failed | | | |\n";
      continue;
    }
    const bench::QemError ce = bench::measure_error(mesh, cg, crosscheck);
    cgal << "| " << c.file << " | CGAL VSA L2,1 mesh | " << k << " | " << cg.num_faces() << " | "
         << pct(ce.reported_hausdorff()) << " | " << pct(ce.rms) << " | " << fmt(cg_s, "%.2f") << " |\n";
    for (const auto& [name, r] : smallest) {
      hvsa::RemeshOptions ro;
      ro.target_faces = cg.num_faces();
      const auto t = Clock::now();
      const hvsa::RemeshResult rm = hvsa::remesh(mesh, r, ro);
      const double rm_s = since(t);
      const bench::QemError e = bench::measure_error(mesh, rm.mesh, crosscheck);
      cgal << "| " << c.file << " | " << name << " remeshed | " << k << " | " << rm.mesh.num_faces()
           << " | " << pct(e.reported_hausdorff()) << " | " << pct(e.rms) << " | " << fmt(rm_s, "%.2f")
           << " |\n";
    }
    if (const bench::MeasuredVariant* b = qem.best(cg.num_faces()))
      cgal << "| " << c.file << " | best QEM (" << b->variant.name << ") | | " << b->variant.faces << " | "
           << pct(b->error.reported_hausdorff()) << " | " << pct(b->error.rms) << " | "
           << fmt(b->variant.seconds, "%.3f") << " |\n";
  }
  const double gh = geo_mean(h_ratios), gr = geo_mean(rms_ratios);
  md << "\nHybrid rows (" << h_ratios.size() << "): goal met on " << goal_met << " of " << goal_rows
     << ". Geometric mean of the H ratio " << ratio(gh) << " (goal ≤ 0.8: " << met(gh <= 0.8)
     << "), of the RMS ratio " << ratio(gr) << " (goal ≤ 1.0: " << met(gr <= 1.0) << ").\n";
  md << "\n### At the triangle count of CGAL's VSA mesh\n\nCGAL 5.5's Variational_shape_approximation "
        "(incremental seeding, run_to_convergence(0.1)) with its own extract_mesh() defaults, its "
        "time including the segmentation; hvsa's L2,1 segmentations at the same k remeshed to its "
        "count (time: the remesh call), and the best QEM there (time: its decimation).\n\n"
     << cgal.str();
  if (variants) md << "\n### Remesher variants\n\n" << var.str();
  return md.str();
}

std::string heldout_table(bool crosscheck) {
  std::ostringstream md;
  md << errors_note(crosscheck)
     << " Held-out meshes (not used to tune the remesher), hybrid k = 30 remeshed to 500 "
        "triangles, each also with Gaussian vertex noise (sigma 1e-4 of the diagonal, seed 1), "
        "and rotor_small twice side by side (two components, k = 60 to 1000). Remeshing with "
        "`hvsa::RemeshOptions{}` and target_faces. Goal per row: H ratio ≤ 1.1.\n\n"
     << header_columns();
  struct Input {
    std::string name;
    hvsa::Mesh mesh;
    int k;
    std::size_t faces;
  };
  std::vector<double> h_ratios, rms_ratios;
  int rows = 0, rows_met = 0;
  for (const std::string file : {"blade.off", "cheese.off", "rotor_small.off"}) {
    const auto path = std::filesystem::path(HVSA_BENCH_SHARED_MESHES) / file;
    if (!std::filesystem::exists(path)) {
      md << missing_line(file, "../shared");
      std::fprintf(stderr, "remesh_compare: %s not found, skipped\n", file.c_str());
      continue;
    }
    std::vector<Input> inputs;
    hvsa::Mesh mesh = hvsa::read_mesh(path.string());
    inputs.push_back({file, mesh, 30, 500});
    inputs.push_back({std::string(file) + " noisy", bench::add_gaussian_noise(mesh, 1e-4, 1), 30, 500});
    if (std::string(file) == "rotor_small.off")
      inputs.push_back({std::string(file) + " ×2", bench::two_components(mesh), 60, 1000});
    for (const Input& in : inputs) {
      QemCache qem(in.mesh, crosscheck);
      for (const auto metric : {hvsa::Metric::L21, hvsa::Metric::L2}) {
        const Row row = run_row(in.name, in.mesh, true, in.k, metric, in.faces, qem, crosscheck);
        const bool ok = row.h_ratio() <= 1.1;
        md << row_line(row, ok ? "yes" : "no (H)");
        h_ratios.push_back(row.h_ratio());
        rms_ratios.push_back(row.rms_ratio());
        ++rows;
        rows_met += ok;
      }
    }
  }
  const double gh = geo_mean(h_ratios);
  md << "\nGoal (H ratio ≤ 1.1) met on " << rows_met << " of " << rows << " rows. Geometric mean of the H ratio "
     << ratio(gh) << " (≤ 1.1: " << met(gh <= 1.1) << "), of the RMS ratio " << ratio(geo_mean(rms_ratios))
     << ".\n";
  return md.str();
}

/// Least-squares slope of log(y) against log(x).
double loglog_slope(const std::vector<double>& x, const std::vector<double>& y) {
  double sx = 0, sy = 0, sxx = 0, sxy = 0;
  int n = 0;
  for (std::size_t i = 0; i < x.size(); ++i) {
    if (!(x[i] > 0 && y[i] > 0)) continue;
    const double lx = std::log(x[i]), ly = std::log(y[i]);
    sx += lx;
    sy += ly;
    sxx += lx * lx;
    sxy += lx * ly;
    ++n;
  }
  const double d = n * sxx - sx * sx;
  return n >= 2 && d > 0 ? (n * sxy - sx * sy) / d : std::nan("");
}

std::string scale_table() {
  std::ostringstream md, fits;
  md << "The scale ladder: fandisk and the rocker arm refined by flat midpoint subdivision (s1..s3: "
        "4, 16, 64 times the triangles, the same surface; s0 the mesh itself, for reference), and "
        "each level with Gaussian vertex noise (sigma 1e-4 of the diagonal, seed 1). Hybrid L2,1 "
        "k = 30 remeshed to 500 triangles with `hvsa::RemeshOptions{}`. For speed the QEM here is "
        "the best by H of only the plane, plane+filter and hvsa simplify variants; QEM s is its "
        "median of 3 runs of the edge_collapse call (hvsa simplify: the whole call), remesh s one "
        "run of `hvsa::remesh`; errors in % of the diagonal from `hvsa::measure_distance`. The "
        "exponent is the least-squares slope of log(remesh s) against log(input triangles) over "
        "s1..s3; goals: exponent ≤ 1.15, and 1.3M triangles remeshed in ≤ 15 s.\n\n"
     << "| mesh | level | input triangles | segment s | remesh s | triangles | H % | best QEM (of 3) | "
        "QEM H % | QEM s | time ratio |\n"
     << "|---|---|---:|---:|---:|---:|---:|---|---:|---:|---:|\n";
  fits << "| ladder | exponent (s1..s3) | goal ≤ 1.15 |\n|---|---:|---|\n";
  double largest_faces = 0, largest_s = std::nan("");
  for (const std::string file : {"fandisk.off", "rocker-arm.off"}) {
    const std::string path = find(file);
    if (path.empty()) {
      md << "| " << file << " | not found (../shared or data/cgal) | | | | | | | | | |\n";
      fits << "| " << file << " | not found | |\n";
      std::fprintf(stderr, "remesh_compare: %s not found, skipped\n", file.c_str());
      continue;
    }
    hvsa::Mesh level = hvsa::read_mesh(path);
    level.source_face.clear();
    level.input_face_count = 0;
    std::vector<double> faces[2], seconds[2];  // clean, noisy
    for (int l = 0; l <= 3; ++l) {
      if (l > 0) level = bench::subdivide_midpoint(level);
      for (int noisy = 0; noisy < 2; ++noisy) {
        if (l == 0 && noisy) continue;
        const hvsa::Mesh mesh = noisy ? bench::add_gaussian_noise(level, 1e-4, 1) : level;
        const std::string name = "s" + std::to_string(l) + (noisy ? " noisy" : "");
        QemCache qem(mesh, false, {"plane", "plane+filter", "hvsa simplify"});
        const Row row = run_row(file + " " + name, mesh, true, 30, hvsa::Metric::L21, 500, qem, false);
        md << "| " << file << " | " << name << " | " << mesh.num_faces() << " | "
           << fmt(row.segment_s, "%.2f") << " | " << fmt(row.remesh_s, "%.2f") << " | " << row.triangles
           << " | " << pct(row.error.hausdorff) << " | " << row.qem_name << " | " << pct(row.qem.hausdorff)
           << " | " << fmt(row.qem_s, "%.3f") << " | " << fmt(row.t_ratio(), "%.1f") << " |\n";
        if (l > 0) {
          faces[noisy].push_back(double(mesh.num_faces()));
          seconds[noisy].push_back(row.remesh_s);
        }
        if (double(mesh.num_faces()) >= largest_faces) {
          if (double(mesh.num_faces()) > largest_faces) largest_s = row.remesh_s;
          else largest_s = std::max(largest_s, row.remesh_s);
          largest_faces = double(mesh.num_faces());
        }
      }
    }
    for (int noisy = 0; noisy < 2; ++noisy) {
      const double e = loglog_slope(faces[noisy], seconds[noisy]);
      fits << "| " << file << (noisy ? " noisy" : "") << " | " << fmt(e, "%.3f") << " | " << met(e <= 1.15)
           << " |\n";
    }
  }
  md << "\n" << fits.str();
  if (largest_faces > 0)
    md << "\nLargest input: " << std::size_t(largest_faces) << " triangles remeshed in "
       << fmt(largest_s, "%.2f") << " s (the slower of clean and noisy; goal 1.3M triangles in ≤ 15 s: "
       << (largest_faces >= 1.25e6 ? met(largest_s <= 15.0) : "not measured, the largest input is smaller")
       << ").\n";
  return md.str();
}

int usage() {
  std::fprintf(stderr,
               "usage: remesh_compare [--output FILE.md] [--variants | --heldout | --scale] [--no-crosscheck]\n");
  return 2;
}

}  // namespace

int main(int argc, char** argv) {
  std::string output;
  bool variants = false, heldout = false, scale = false, crosscheck = true;
  for (int i = 1; i < argc; ++i) {
    if (!std::strcmp(argv[i], "--output") && i + 1 < argc) output = argv[++i];
    else if (!std::strcmp(argv[i], "--variants")) variants = true;
    else if (!std::strcmp(argv[i], "--heldout")) heldout = true;
    else if (!std::strcmp(argv[i], "--scale")) scale = true;
    else if (!std::strcmp(argv[i], "--no-crosscheck")) crosscheck = false;
    else return usage();
  }
  if (int(variants) + int(heldout) + int(scale) > 1) return usage();
  const std::string text = heldout ? heldout_table(crosscheck) : scale ? scale_table() : main_table(variants, crosscheck);
  if (output.empty()) std::fputs(text.c_str(), stdout);
  else std::ofstream(output) << text;
  return 0;
}
