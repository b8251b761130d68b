// The generated CAD parts with ground truth (tests/support/cad_generator.h),
// approximated at k = the number of patches under both metrics with every
// type allowed: type accuracy and patch recovery per part (the cones-and-tori
// issue's definitions, tests/support/ground_truth.h), hvsa's fitted cone
// half-angles against the true ones, and the reference's figures beside.
//
//   generated_parts [--parts N] [--first S] [--seeds A B] [--noise F] [--no-ransac] [--write DIR] [--output FILE]
//
// The reference is CGAL's Efficient RANSAC at the best configuration of its
// sweep per part (bench/ransac_reference.h: about a minute per part);
// --no-ransac leaves it out.
// --seeds A B runs hvsa with every Options::seed in [A, B] and reports the
// worst; --write DIR writes each part as DIR/part_S.off with
// DIR/part_S.facelabels.txt ("patch type" per face, the ABC files' format);
// --noise F displaces every vertex by isotropic Gaussian noise of σ = F times
// the part's bounding-box diagonal (a scan's noise; the same for hvsa and the
// reference).
#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <optional>
#include <sstream>
#include <string>
#include <vector>

#include "hvsa/approximate.h"
#include "hvsa/io.h"
#include "ransac_reference.h"
#include "support/cad_generator.h"
#include "support/shapes.h"
#include "support/ground_truth.h"
#include "text_file.h"

namespace {

using Clock = std::chrono::steady_clock;
constexpr double kDeg = 180 / M_PI;

struct Score {
  double type_accuracy = 1, patch_recovery = 1;
  int recovered = 0, patches = 0;
  double worst_cone_deg = 0;  // over cone patches recovered as cones
  double seconds = 0;
};

Score run_hvsa(const hvsa::test::LabelledMesh& part, hvsa::Metric metric, std::uint64_t seed) {
  hvsa::Options o;
  o.proxies = part.num_patches();
  o.metric = metric;
  o.seed = seed;
  o.primitives = hvsa::Primitives::all();
  const auto t0 = Clock::now();
  const hvsa::Result r = hvsa::approximate(part.mesh, o);
  Score s;
  s.seconds = std::chrono::duration<double>(Clock::now() - t0).count();
  std::vector<std::optional<hvsa::ProxyType>> type;
  for (const auto& g : r.regions) type.push_back(hvsa::type_of(g.proxy));
  const auto t = hvsa::test::score_against_truth(hvsa::face_areas(part.mesh), part.patch, part.patch_type,
                                                 r.labels, type);
  s.type_accuracy = t.type_accuracy;
  s.patch_recovery = t.patch_recovery;
  s.recovered = t.recovered;
  s.patches = t.patches;
  if (std::getenv("HVSA_BENCH_DETAIL"))  // the patches missed, on stderr
    for (int p = 0; p < part.num_patches(); ++p)
      if (!t.patch_recovered[p])
        std::fprintf(stderr, "  %s %s seed %d: patch %d (%s) -> region %d (%s), %.1f %% of the patch\n",
                     part.name.c_str(), metric == hvsa::Metric::L21 ? "L2,1" : "L2", int(seed), p,
                     std::string(hvsa::type_name(part.patch_type[p])).c_str(), t.match[p],
                     t.match[p] >= 0 ? std::string(hvsa::type_name(r.regions[t.match[p]].proxy)).c_str() : "-",
                     100 * t.coverage[p]);
  for (int p = 0; p < part.num_patches(); ++p)
    if (t.patch_recovered[p] && part.patch_type[p] == hvsa::ProxyType::Cone) {
      const auto& got = std::get<hvsa::Cone>(r.regions[t.match[p]].proxy);
      const auto& truth = std::get<hvsa::Cone>(part.patch_proxy[p]);
      s.worst_cone_deg = std::max(s.worst_cone_deg, std::abs(got.half_angle - truth.half_angle) * kDeg);
    }
  return s;
}

// The worst of several seeds: least type accuracy, then least recovery.
Score worst_of(const hvsa::test::LabelledMesh& part, hvsa::Metric metric, int first, int last) {
  Score worst;
  worst.recovered = part.num_patches() + 1;
  for (int seed = first; seed <= last; ++seed) {
    const Score s = run_hvsa(part, metric, static_cast<std::uint64_t>(seed));
    if (seed == first || s.type_accuracy < worst.type_accuracy ||
        (s.type_accuracy == worst.type_accuracy && s.recovered < worst.recovered)) {
      const double cone = std::max(worst.worst_cone_deg, s.worst_cone_deg), secs = worst.seconds + s.seconds;
      worst = s;
      worst.worst_cone_deg = cone;
      worst.seconds = secs;
    } else {
      worst.worst_cone_deg = std::max(worst.worst_cone_deg, s.worst_cone_deg);
      worst.seconds += s.seconds;
    }
  }
  worst.seconds /= (last - first + 1);
  return worst;
}

void write_part(const hvsa::test::LabelledMesh& part, const std::string& dir) {
  std::filesystem::create_directories(dir);
  hvsa::test::write_off(dir + "/" + part.name + ".off", part.mesh);
  std::ostringstream labels;
  for (int p : part.patch) labels << p << ' ' << hvsa::type_name(part.patch_type[p]) << '\n';
  bench::write_text_file(dir + "/" + part.name + ".facelabels.txt", labels.str());
}

}  // namespace

int main(int argc, char** argv) {
  int parts = 10, first = 0, seed_lo = 0, seed_hi = 0;
  double noise = 0;
  std::string write_dir, output;
  bool ransac = true;
  for (int i = 1; i < argc; ++i) {
    const std::string a = argv[i];
    if (a == "--parts" && i + 1 < argc) parts = std::atoi(argv[++i]);
    else if (a == "--first" && i + 1 < argc) first = std::atoi(argv[++i]);
    else if (a == "--seeds" && i + 2 < argc) seed_lo = std::atoi(argv[++i]), seed_hi = std::atoi(argv[++i]);
    else if (a == "--write" && i + 1 < argc) write_dir = argv[++i];
    else if (a == "--noise" && i + 1 < argc) noise = std::atof(argv[++i]);
    else if (a == "--no-ransac") ransac = false;
    else if (a == "--output" && i + 1 < argc) output = argv[++i];
    else {
      std::fprintf(stderr, "usage: generated_parts [--parts N] [--first S] [--seeds A B] [--noise F] [--no-ransac] [--write DIR] "
                           "[--output FILE]\n");
      return 2;
    }
  }
  std::ostringstream md;
  md << "Parts " << first << "–" << first + parts - 1 << " of tests/support/cad_generator.h, k = the number of "
     << "patches, every type allowed";
  if (seed_hi > seed_lo) md << ", the worst of seeds " << seed_lo << "–" << seed_hi;
  if (noise > 0) md << ", vertices displaced by isotropic Gaussian noise of σ = " << noise << " × the diagonal";
  md << ".\n\n| part | faces | patches | chamfers | stretch | L2,1 types | L2,1 patches | L2 types | L2 patches "
        "| worst cone angle error | hvsa s | RANSAC types | RANSAC patches | RANSAC ε, normals |\n"
        "|---|---:|---:|---|---:|---:|---:|---:|---:|---:|---:|---:|---:|---|\n";
  double sum_types[2] = {0, 0}, min_types[2] = {1, 1};
  int rec[2] = {0, 0}, total_patches = 0, ransac_rec = 0;
  double ransac_types = 0, ransac_min = 1;
  for (int i = first; i < first + parts; ++i) {
    const auto params = hvsa::test::cad_part_parameters(static_cast<std::uint64_t>(i));
    auto part = hvsa::test::random_cad_part(static_cast<std::uint64_t>(i));
    if (noise > 0)
      part.mesh = hvsa::test::with_noise(std::move(part.mesh), noise * hvsa::bounding_box_diagonal(part.mesh),
                                         static_cast<unsigned>(1000 + i));
    if (!write_dir.empty()) write_part(part, write_dir);
    Score s[2];
    int m = 0;
    for (hvsa::Metric metric : {hvsa::Metric::L21, hvsa::Metric::L2}) {
      s[m] = worst_of(part, metric, seed_lo, seed_hi);
      sum_types[m] += s[m].type_accuracy;
      min_types[m] = std::min(min_types[m], s[m].type_accuracy);
      rec[m] += s[m].recovered;
      ++m;
    }
    total_patches += part.num_patches();
    std::string reference = " – | – | – |";
    if (ransac) {
      const hvsa::bench::RansacResult rr = hvsa::bench::ransac_best(part.mesh, part.patch, part.patch_type);
      ransac_types += rr.score.type_accuracy;
      ransac_min = std::min(ransac_min, rr.score.type_accuracy);
      ransac_rec += rr.score.recovered;
      char cell[200];
      std::snprintf(cell, sizeof cell, " %.1f %% | %d/%d | %.3g diag, %s |", 100 * rr.score.type_accuracy,
                    rr.score.recovered, rr.score.patches, rr.epsilon,
                    std::string(hvsa::bench::sample_normals_name(rr.normals)).c_str());
      reference = cell;
    }
    char row[512];
    std::snprintf(row, sizeof row,
                  "| %s | %zu | %d | %.0f°, %.0f°%s | %.2f | %.1f %% | %d/%d | %.1f %% | %d/%d | %.2f° | %.1f |",
                  part.name.c_str(), part.mesh.num_faces(), part.num_patches(), params.chamfer_deg,
                  params.hole_chamfer_deg,
                  params.bottom_chamfer ? (", " + std::to_string(int(std::lround(params.bottom_chamfer_deg))) + "°").c_str() : "",
                  params.stretch, 100 * s[0].type_accuracy, s[0].recovered, s[0].patches, 100 * s[1].type_accuracy,
                  s[1].recovered, s[1].patches, std::max(s[0].worst_cone_deg, s[1].worst_cone_deg),
                  s[0].seconds + s[1].seconds);
    md << row << reference << '\n';
    std::fprintf(stderr, "generated_parts: %s done\n", part.name.c_str());
  }
  char sum[400];
  std::snprintf(sum, sizeof sum,
                "\nMean type accuracy L2,1 %.1f %% (least %.1f %%), L2 %.1f %% (least %.1f %%); patches recovered "
                "L2,1 %d/%d (%.1f %%), L2 %d/%d (%.1f %%).\n",
                100 * sum_types[0] / parts, 100 * min_types[0], 100 * sum_types[1] / parts, 100 * min_types[1],
                rec[0], total_patches, 100.0 * rec[0] / total_patches, rec[1], total_patches,
                100.0 * rec[1] / total_patches);
  md << sum;
  if (ransac) {
    std::snprintf(sum, sizeof sum,
                  "CGAL Efficient RANSAC (best of its sweep per part): mean type accuracy %.1f %% (least %.1f %%), "
                  "patches recovered %d/%d (%.1f %%).\n",
                  100 * ransac_types / parts, 100 * ransac_min, ransac_rec, total_patches,
                  100.0 * ransac_rec / total_patches);
    md << sum;
  }
  if (output.empty()) std::printf("%s", md.str().c_str());
  else bench::write_text_file(output, md.str());
  return 0;
}
