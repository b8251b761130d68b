// Automatic k against a sweep (issue "Automatic k"): for each part, tolerance
// and primitive set, approximate_to_tolerance's pick, whether it meets the
// tolerance, the smallest k meeting it found by a sweep of fixed-k runs
// (same options and seed), their ratio, and the time of the search against
// one fixed-k run at the picked k (median of --repeat runs each).
//
// Times are those of the command line (--cli PATH, the hvsa binary):
// `hvsa approximate MESH -k auto --tolerance T` against `hvsa approximate
// MESH -k K` at its pick K, same options, -q, every output written. Without
// --cli, of the library: approximate_to_tolerance against approximate() +
// the vertex projection + the full measurement at K. The sweep: k = components, then every `step` = ceil(K / 8)
// up to K (the pick) and K itself; below the first k that meets the
// tolerance, every k of the step before it. A k between coarse points below
// an earlier coarse hit is not tried (the error is not monotone in k).
//
// Usage: autok_report [--repeat N] [--out FILE] [--cli PATH] [--rows mesh:T:types,...]
// (types: hybrid or plane), or autok_report --curve mesh:kmax:types: the
// Hausdorff and RMS errors of fixed-k runs for k = components .. kmax, one
// "k hausdorff rms" line each (the README's error-against-k picture).
#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <stdexcept>
#include <filesystem>
#include <sstream>
#include <string>
#include <vector>

#include "bench_meshes.h"
#include "hvsa/approximate.h"
#include "hvsa/distance.h"
#include "hvsa/io.h"
#include "hvsa/projection.h"
#include "hvsa/tolerance.h"
#include "text_file.h"

namespace {

using Clock = std::chrono::steady_clock;


double since(Clock::time_point t) { return std::chrono::duration<double>(Clock::now() - t).count(); }

struct Row {
  std::string mesh;
  double tolerance;
  bool plane;
};

hvsa::Options options_for(bool plane) {
  hvsa::Options o;
  if (plane) o.primitives = hvsa::Primitives::only({hvsa::ProxyType::Plane});
  return o;
}

// One fixed-k run: its relative Hausdorff error and seconds.
std::pair<double, double> fixed_run(const hvsa::Mesh& mesh, bool plane, int k) {
  hvsa::Options o = options_for(plane);
  o.proxies = k;
  const auto t0 = Clock::now();
  const hvsa::Result r = hvsa::approximate(mesh, o);
  const hvsa::DistanceReport d = hvsa::measure_distance(mesh, hvsa::project_vertices(mesh, r));
  return {d.hausdorff / d.diagonal, since(t0)};
}

// Seconds of one command (its outputs into a fresh temporary directory).
double cli_run(const std::string& cli, const std::string& args) {
  const std::string dir = (std::filesystem::temp_directory_path() / "autok_report_run").string();
  std::filesystem::remove_all(dir);
  const auto t0 = Clock::now();
  const int status = std::system((cli + " approximate " + args + " -q -o " + dir + " > /dev/null 2>&1").c_str());
  const double s = since(t0);
  if (status != 0) throw std::runtime_error(cli + " approximate " + args + ": failed");
  return s;
}

std::vector<Row> parse_rows(const std::string& list) {
  std::vector<Row> rows;
  std::stringstream in(list);
  std::string item;
  while (std::getline(in, item, ',')) {
    const auto a = item.find(':'), b = item.rfind(':');
    rows.push_back({item.substr(0, a), std::stod(item.substr(a + 1, b - a - 1)), item.substr(b + 1) == "plane"});
  }
  return rows;
}

}  // namespace

int main(int argc, char** argv) {
  int repeat = 3;
  std::string out = "autok_report.md", list, curve, cli;
  for (int i = 1; i + 1 < argc; i += 2) {
    const std::string flag = argv[i];
    if (flag == "--repeat") repeat = std::stoi(argv[i + 1]);
    else if (flag == "--out") out = argv[i + 1];
    else if (flag == "--rows") list = argv[i + 1];
    else if (flag == "--curve") curve = argv[i + 1];
    else if (flag == "--cli") cli = argv[i + 1];
  }
  if (!curve.empty()) {
    const Row row = parse_rows(curve).front();  // mesh:kmax:types, kmax in the tolerance's place
    const hvsa::Mesh mesh = hvsa::read_mesh(bench::find_mesh(row.mesh));
    for (int k = hvsa::count_components(mesh); k <= int(row.tolerance); ++k) {
      hvsa::Options o = options_for(row.plane);
      o.proxies = k;
      const hvsa::DistanceReport d = hvsa::measure_distance(mesh, hvsa::project_vertices(mesh, hvsa::approximate(mesh, o)));
      std::printf("%d %.6g %.6g\n", k, d.hausdorff / d.diagonal, d.rms / d.diagonal);
      std::fflush(stdout);
    }
    return 0;
  }
  if (list.empty())
    for (const char* m : {"fandisk.off", "mech-holes-shark.off", "blade.off", "cheese.off", "rotor_small.off"})
      for (const char* t : {"0.005", "0.01"})
        for (const char* p : {"hybrid", "plane"}) list += std::string(list.empty() ? "" : ",") + m + ":" + t + ":" + p;
  std::ostringstream md;
  md << "| mesh | faces | T | types | met T | k picked | error | fixed-k error at pick | smallest k meeting T (sweep) | k ratio | "
        "fixed-k runs | auto-k s | fixed-k s at pick | time ratio | search steps | counted |\n"
     << "|---|---:|---:|---|---|---:|---:|---:|---:|---:|---:|---:|---:|---:|---:|---|\n";
  int counted = 0, passed = 0;
  for (const Row& row : parse_rows(list)) {
    const std::string path = bench::find_mesh(row.mesh);
    if (path.empty()) {
      std::fprintf(stderr, "%s: not found\n", row.mesh.c_str());
      continue;
    }
    const hvsa::Mesh mesh = hvsa::read_mesh(path);
    hvsa::ToleranceOptions t;
    t.tolerance = row.tolerance;
    std::vector<double> auto_times;
    hvsa::ToleranceResult r;
    const int library_runs = cli.empty() ? repeat : 1;  // with --cli, the library gives k and the errors
    for (int i = 0; i < library_runs; ++i) {
      const auto t0 = Clock::now();
      r = hvsa::approximate_to_tolerance(mesh, options_for(row.plane), t);
      auto_times.push_back(since(t0));
    }
    const int K = int(r.result.regions.size());
    const bool cap = !r.met && K >= t.max_proxies;
    std::vector<double> fixed_times;
    double error_at_k = 0;
    for (int i = 0; i < library_runs; ++i) {
      const auto [e, s] = fixed_run(mesh, row.plane, K);
      fixed_times.push_back(s);
      error_at_k = e;
    }
    if (!cli.empty()) {
      const std::string types = row.plane ? " --primitives plane" : "";
      char tol[32];
      std::snprintf(tol, sizeof tol, "%g", row.tolerance);
      auto_times.clear();
      fixed_times.clear();
      for (int i = 0; i < repeat; ++i) {
        auto_times.push_back(cli_run(cli, path + " -k auto --tolerance " + tol + types));
        fixed_times.push_back(cli_run(cli, path + " -k " + std::to_string(K) + types));
      }
    }
    // The sweep.
    const int c = hvsa::count_components(mesh);
    const int step = std::max(1, (K - c + 7) / 8);
    int first = -1, runs = 0;
    for (int k = c; k <= K && first < 0; k = (k < K && k + step > K) ? K : k + step) {
      ++runs;
      if (fixed_run(mesh, row.plane, k).first <= row.tolerance) first = k;
      if (k == K) break;
    }
    int smallest = first;
    if (first > c)
      for (int k = std::max(c, first - step + 1); k < first; ++k) {
        ++runs;
        if (fixed_run(mesh, row.plane, k).first <= row.tolerance) {
          smallest = k;
          break;
        }
      }
    const double ta = bench::median(auto_times), tf = bench::median(fixed_times);
    // No fixed k up to the pick meets T: the smallest is above K, the ratio below 1.
    const double kratio = smallest > 0 ? double(K) / smallest : 0;
    const bool k_ok = smallest > 0 ? kratio <= 1.2 : r.met;
    const bool row_counted = !cap;
    const bool ok = r.met && k_ok && ta <= 3 * tf;
    counted += row_counted;
    passed += row_counted && ok;
    char line[1024];
    std::snprintf(line, sizeof line,
                  "| %s | %zu | %g | %s | %s | %d | %.5f | %.5f | %s | %s | %d | %.2f | %.2f | %.2f | %zu | %s |\n",
                  row.mesh.c_str(), mesh.num_faces(), row.tolerance, row.plane ? "plane" : "hybrid",
                  r.met ? "yes" : "no", K, r.error, error_at_k, smallest > 0 ? std::to_string(smallest).c_str() : "> K (none <= K)",
                  smallest > 0 ? std::to_string(kratio).substr(0, 5).c_str() : "< 1", runs, ta, tf, ta / tf, r.log.size(),
                  cap ? "no (cap)" : ok ? "yes: pass" : "yes: FAIL");
    md << line;
    std::fprintf(stderr, "%s", line);
  }
  md << "\nRows counted: " << counted << ", passing all three goals (met T, k ratio <= 1.2, time ratio <= 3): "
     << passed << ".\n";
  bench::write_text_file(out, md.str());
  std::printf("%s", md.str().c_str());
  return 0;
}
