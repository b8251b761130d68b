#include "hvsa/approximate.h"

#include <algorithm>
#include <chrono>
#include <string>

#include "mesh/face_adjacency.h"
#include "mesh/face_data.h"
#include "vsa/multiresolution.h"
#include "vsa/pipeline.h"

namespace hvsa {

int count_components(const Mesh& mesh) {
  const auto adjacency = detail::build_face_adjacency(mesh.triangles);
  std::vector<int> component;
  const int n = detail::label_components(adjacency, component);
  std::vector<char> has_area(n, 0);
  const FaceData faces = compute_face_data(mesh);
  for (std::size_t f = 0; f < faces.size(); ++f)
    if (faces.area[f] > 0) has_area[component[f]] = 1;
  int count = 0;
  for (char c : has_area) count += c;
  return count;
}

namespace detail {

namespace {
double seconds(std::chrono::steady_clock::time_point a, std::chrono::steady_clock::time_point b) {
  return std::chrono::duration<double>(b - a).count();
}
}  // namespace

Options with_stage_progress(const Options& options, PipelineProgress& progress) {
  Options run_options = options;
  if (options.progress)
    run_options.progress = [&progress, user = options.progress](const Progress& p) {
      Progress q = p;
      q.stage = progress.stage;
      if (q.phase == "teleport") q.fraction = progress.teleport_fraction;
      user(q);
    };
  return run_options;
}

bool teleports_stopped_paying(const std::vector<double>& energy_before, int proxies) {
  constexpr std::size_t kWindow = 8;
  constexpr double kShare = 0.5;
  const std::size_t n = energy_before.size();
  if (n <= kWindow || proxies < 1) return false;
  const double now = energy_before[n - 1];
  return energy_before[n - 1 - kWindow] - now < kShare * now / proxies;
}

PhaseRun converge_and_teleport(HybridVsa& vsa, const Options& options, bool hybrid, int attempts,
                               PipelineProgress& progress) {
  const Convergence& rules = hybrid ? options.hybrid : options.planar;
  using Clock = std::chrono::steady_clock;
  const auto a = Clock::now();
  PhaseRun run;
  run.converged = vsa.run_to_convergence(rules.max_iterations);
  const auto b = Clock::now();
  int kept = 0, n = 0;
  // Batches first (one convergence judges many teleports; a batch of m
  // counts as m attempts), halved when one fails, then single teleports.
  if (options.teleport_batch > 0) {
    for (int m = vsa.num_proxies() / options.teleport_batch; m >= 2;) {
      m = std::min(m, attempts - n);
      if (m < 2) break;
      progress.teleport_fraction = double(n + m) / std::max(1, attempts);
      const int got = vsa.teleport(m);
      kept += got;
      n += m;
      if (got == 0) m /= 2;
    }
  }
  // Teleport until three attempts in a row fail to lower the energy, or
  // the kept ones no longer pay (teleports_stopped_paying).
  std::vector<double> energy_before;  // before each single attempt, the current energy last
  for (int failures = 0; n < attempts && failures < 3; ++n) {
    energy_before.push_back(vsa.energy());
    if (teleports_stopped_paying(energy_before, vsa.num_proxies())) break;
    progress.teleport_fraction = double(n + 1) / std::max(1, attempts);
    const bool ok = vsa.teleport();
    if (options.progress)
      options.progress({"teleport", vsa.iterations(), vsa.num_proxies(), vsa.energy(), progress.stage,
                        progress.teleport_fraction});
    kept += ok;
    failures = ok ? 0 : failures + 1;
  }
  run.kept = kept;
  run.lloyd_seconds = seconds(a, b);
  run.teleport_seconds = seconds(b, Clock::now());
  return run;
}

Result run_pipeline(HybridVsa& vsa, const Options& options, PipelineProgress& progress, double setup_seconds,
                    bool polish) {
  using Clock = std::chrono::steady_clock;
  const auto t1 = Clock::now();
  vsa.initialize_seeds();
  const auto t2 = Clock::now();
  Result r;
  double lloyd = 0, teleport = 0;
  bool converged = false;
  const int attempts = options.max_teleports.value_or(options.proxies);
  auto run_phase = [&](const char* name, bool hybrid) {
    const int it0 = vsa.iterations();
    const PhaseRun run = converge_and_teleport(vsa, options, hybrid, attempts, progress);
    converged = run.converged;
    lloyd += run.lloyd_seconds;
    teleport += run.teleport_seconds;
    r.phases.push_back({name, vsa.iterations() - it0, run.kept, vsa.energy(),
                        run.lloyd_seconds + run.teleport_seconds});
  };
  // Progressive partitioning (paper §3): planes, then spheres and cylinders,
  // then blends, each until the energy is stable.
  // A phase is named for its types ("spheres+cylinders", "cones+tori") and runs when
  // options.primitives allows one of them.
  int last_phase = 0;
  for (ProxyType t : all_proxy_types()) last_phase = std::max(last_phase, proxy_type_phase(t));
  for (int phase = 0; phase <= last_phase; ++phase) {
    std::string name;
    bool allowed = phase == 0;
    for (ProxyType t : all_proxy_types())
      if (proxy_type_phase(t) == phase) {
        if (!name.empty()) name += '+';
        name += type_plural(t);
        allowed = allowed || options.primitives.allows(t);
      }
    if (!allowed) continue;
    progress.stage = name;
    if (phase > 0) vsa.set_phase(phase);
    run_phase(name.c_str(), phase > 0);
  }
  const auto t3 = Clock::now();
  std::vector<PhaseReport> phases = std::move(r.phases);
  // The polish fits each proxy to its faces by distance: seconds at 10⁶ faces.
  if (polish && options.progress)
    options.progress({"polish", vsa.iterations(), vsa.num_proxies(), vsa.energy(), "", -1});
  r = polish ? vsa.polished_result() : vsa.result();
  r.phases = std::move(phases);
  r.converged = converged;
  r.timings = {setup_seconds, seconds(t1, t2), lloyd, teleport};
  (void)t3;
  return r;
}


Result approximate_directly(const Mesh& mesh, const Options& options, bool polish) {
  const auto t0 = std::chrono::steady_clock::now();
  // Progress names the stage of progressive partitioning and, during
  // teleports, how many attempts of the most allowed have been made.
  PipelineProgress progress;
  // Face data, adjacency and curvature: seconds at 10⁶ faces, before any seed.
  if (options.progress) options.progress({"setup", 0, 0, 0, "", -1});
  HybridVsa vsa(mesh, with_stage_progress(options, progress));
  return run_pipeline(vsa, options, progress, seconds(t0, std::chrono::steady_clock::now()), polish);
}

}  // namespace detail

Result approximate(const Mesh& mesh, const Options& options) {
  if (auto r = detail::approximate_coarse_to_fine(mesh, options)) return std::move(*r);
  return detail::approximate_directly(mesh, options);
}

std::vector<int> input_face_labels(const Mesh& mesh, const Result& result) {
  if (mesh.source_face.empty()) return result.labels;
  const FaceData faces = compute_face_data(mesh);
  std::vector<int> labels(mesh.num_input_faces(), -1);
  std::vector<double> best(mesh.num_input_faces(), -1.0);
  for (std::size_t t = 0; t < mesh.num_faces(); ++t) {
    const int s = mesh.source_face[t];
    if (faces.area[t] > best[s]) best[s] = faces.area[t], labels[s] = result.labels[t];
  }
  return labels;
}

}  // namespace hvsa
