// Coarse to fine (issue 11). Lloyd iteration on 10⁶ faces costs a flooding of
// them all per step, and the hybrid phases take hundreds of steps. The
// structure of a part (which regions, of which type) is already visible at
// 5·10⁴ faces, so the whole of progressive partitioning, teleports included,
// runs on a coarse copy. The full mesh then takes the coarse proxies: one
// flooding from them labels it, and a few Lloyd iterations, in which each
// region keeps its type and refines its proxy from the coarse one, move the
// boundaries to the full mesh's faces.
#include "vsa/multiresolution.h"

#include <algorithm>
#include <chrono>
#include <limits>
#include <string>

#include <tbb/parallel_for.h>
#include <tbb/task_group.h>

#include "approximation/block_collapse.h"
#include "hvsa/errors.h"
#include "mesh/face_data.h"
#include "proxies/metric.h"
#include "proxies/proxy_types.h"
#include "vsa/engine.h"
#include "vsa/flooding.h"
#include "vsa/region_fitting.h"
#include "vsa/regions.h"

namespace hvsa::detail {
namespace {

using Clock = std::chrono::steady_clock;

double seconds_since(Clock::time_point t) {
  return std::chrono::duration<double>(Clock::now() - t).count();
}

// Per region of the coarse result: its face of least error density (the
// seed its flooding would start from), or -1 for a region without area.
std::vector<int> coarse_seeds(const FaceData& faces, const Result& r, Metric metric) {
  std::vector<int> seed(r.regions.size(), -1);
  for (const Region& g : r.regions) {
    const RegionProxy local{translated(g.proxy, -faces.origin), g.normal_flipped};
    double best = std::numeric_limits<double>::infinity();
    for (int f : g.faces) {
      const double a = faces.area[f];
      if (!(a > 0)) continue;
      const double e = face_error(faces, metric, f, local);
      if (e / a < best) best = e / a, seed[g.id] = f;
    }
  }
  return seed;
}

// Per coarse region: the full-mesh face nearest its coarse seed among those
// whose normal is within 60° of the seed's (-1: none).
std::vector<int> fine_seeds(const VsaState& s, const Mesh& coarse, const Result& r, Metric metric) {
  const FaceData cf = compute_face_data(coarse);
  const std::vector<int> seed = coarse_seeds(cf, r, metric);
  std::vector<int> out(r.regions.size(), -1);
  tbb::parallel_for(std::size_t(0), r.regions.size(), [&](std::size_t i) {
    if (seed[i] < 0) return;
    const Eigen::Vector3d at = cf.barycenter[seed[i]] + cf.origin - s.faces.origin;
    const Eigen::Vector3d& n = cf.normal[seed[i]];
    double best = std::numeric_limits<double>::infinity();
    for (int f = 0; f < s.num_faces(); ++f) {
      if (!(s.faces.area[f] > 0) || s.faces.normal[f].dot(n) < 0.5) continue;
      const double d = (s.faces.barycenter[f] - at).squaredNorm();
      if (d < best) best = d, out[i] = f;
    }
  });
  return out;
}

}  // namespace

Mesh coarse_copy(const Mesh& mesh, std::size_t target_faces, const std::function<void(const Progress&)>& progress) {
  // Edge collapse of the whole mesh. Vertex clustering first (Lindstrom
  // 2000) was a third of the cost, but cells that hold two sheets or a fold
  // weld them: the copy of the noised rocker arm at 1.3M triangles had 7,645
  // edges not shared by two triangles (the mesh: none), fandisk subdivided
  // to 828K had 566 and 47 faces of no area; flooding crosses edges, and
  // fandisk's partition at k = 200 had 2.1 times the energy on that copy
  // (bench/RESULTS.md, "Multi-resolution against the direct run").
  // In 8 blocks side by side first (block_collapse.h).
  check_collapse_size(mesh, "coarse copy");
  CollapseOptions co;
  co.target_faces = target_faces;
  if (progress)
    co.progress = collapse_progress(mesh.num_faces(), target_faces, [&progress](double done) {
      progress({"coarse copy", 0, 0, 0, "", done});
    });
  CollapseResult c = collapse_edges_in_blocks(mesh, co, spatial_blocks(mesh, 3), 8,
                                            first_stage_faces(mesh.num_faces(), target_faces, 2));
  Mesh out;
  out.positions = std::move(c.positions);
  out.triangles = std::move(c.triangles);
  return out;
}

std::optional<Result> approximate_coarse_to_fine(const Mesh& mesh, const Options& options) {
  const Multiresolution& mr = options.multiresolution;
  // The coarse copy holds at least kFacesPerRegion faces per region (fewer,
  // and narrow patches such as fillets lose their type: measured on
  // tests/multiresolution_test.cpp), and the mesh at least twice as many.
  constexpr std::size_t kFacesPerRegion = 250;
  const std::size_t target = std::max(mr.coarse_faces, kFacesPerRegion * std::size_t(std::max(options.proxies, 1)));
  if (!mr.enabled || mesh.num_faces() < mr.min_faces || mesh.num_faces() < 2 * target) return std::nullopt;
  validate(options);
  validate(mesh);
  const auto t0 = Clock::now();
  Engine e;
  Options fine_options = options;
  fine_options.planar = fine_options.hybrid = mr.fine;
  if (options.progress)
    fine_options.progress = [&](const Progress& p) {
      Progress q = p;
      q.stage = "fine";
      options.progress(q);
    };
  VsaState& s = e.s;
  // The copy and the full mesh's setup are independent: side by side.
  Mesh coarse;
  tbb::task_group both;
  both.run([&] { coarse = coarse_copy(mesh, target, options.progress); });
  both.run_and_wait([&] { initialize(e.s, mesh, fine_options); });
  if (count_components(coarse) != s.num_area_components) return std::nullopt;
  Options coarse_options = options;
  coarse_options.multiresolution.enabled = false;
  if (options.progress)
    coarse_options.progress = [&](const Progress& p) {
      Progress q = p;
      q.stage = "coarse" + (q.stage.empty() ? std::string() : " " + q.stage);
      options.progress(q);
    };
  const double setup = seconds_since(t0);
  Result coarse_result;
  try {
    // The engine's own proxies seed the fine run, which refines them under
    // the metric; only the fine result is polished by distance.
    coarse_result = approximate_directly(coarse, coarse_options, /*polish=*/false);
  } catch (const InputError&) {
    return std::nullopt;  // k does not fit the coarse copy
  }
  const auto t1 = Clock::now();

  // The full mesh takes the coarse proxies, each seeded at the mesh face
  // nearest its coarse seed (fine_seeds), and the final phase's types.
  if (options.progress) options.progress({"seeding", 0, 0, 0, "fine", -1});
  const std::vector<int> forced = fine_seeds(s, coarse, coarse_result, options.metric);
  for (const Region& g : coarse_result.regions)
    s.proxies.push_back({translated(g.proxy, -s.faces.origin), g.normal_flipped});
  if (std::find(forced.begin(), forced.end(), -1) != forced.end()) return std::nullopt;
  // Every part of the mesh needs a seed of its own, or its faces would go to
  // a proxy across a gap.
  std::vector<char> seeded(s.num_components, 0);
  for (int f : forced) seeded[s.component[f]] = 1;
  for (int f = 0; f < s.num_faces(); ++f)
    if (s.faces.area[f] > 0 && !seeded[s.component[f]]) return std::nullopt;
  for (const ProxyTypeTraits& t : proxy_types())
    s.allowed.type[static_cast<int>(t.type)] = t.phase == 0 || options.primitives.allows(t.type);
  s.keep_types = true;
  s.label.assign(s.num_faces(), -1);
  choose_seeds(s, forced);
  flood(s);
  fit_proxies(s);
  evaluate_energy(s);
  ++s.iterations;
  if (options.progress) options.progress({"lloyd", s.iterations, s.num_proxies(), s.energy, "fine", -1});
  s.history.push_back(s.energy);
  const bool converged = e.converge(mr.fine.max_iterations, true);
  const double fine_seconds = seconds_since(t1);

  if (options.progress) options.progress({"polish", s.iterations, s.num_proxies(), s.energy, "fine", -1});
  Result r = make_result(e, true);
  for (PhaseReport p : coarse_result.phases) {
    p.name = "coarse " + p.name;
    r.phases.push_back(std::move(p));
  }
  r.phases.push_back({"fine", s.iterations, 0, s.energy, fine_seconds});
  r.iterations += coarse_result.iterations;
  r.teleports = coarse_result.teleports;
  r.teleports_tried = coarse_result.teleports_tried;
  r.converged = converged;
  r.coarse_faces = coarse.num_faces();
  r.timings = coarse_result.timings;
  r.timings.setup += setup;
  r.timings.lloyd += fine_seconds;
  return r;
}

}  // namespace hvsa::detail
