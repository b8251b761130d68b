// The paper's comparisons (§4, Fig. 2, 3, 9): segment, remesh to about the
// same triangle count, and measure each coarse mesh and each vertex
// projection against the input; plain QEM at the same count alongside.
// `--variants` also compares the remesher's choices (decimate the input or the
// projected mesh, QEM optimum or on-proxy placement, whose status sets F),
// which is how the defaults were chosen.
#include <chrono>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include "hvsa/approximate.h"
#include "hvsa/distance.h"
#include "hvsa/io.h"
#include "hvsa/projection.h"
#include "hvsa/remesh.h"
#include "cgal_vsa_mesh.h"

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

struct Case {
  std::string file;
  std::size_t faces;  // remeshing target
  std::vector<std::pair<bool, int>> runs;  // (hybrid, k), each under L2,1 and L2
};

hvsa::Result segment(const hvsa::Mesh& mesh, bool hybrid, int k, hvsa::Metric metric,
                     double& seconds) {
  hvsa::Options o;
  o.proxies = k;
  o.metric = metric;
  if (!hybrid) o.primitives = {true, false, false, false};
  const auto t = Clock::now();
  hvsa::Result r = hvsa::approximate(mesh, o);
  seconds = since(t);
  return r;
}

std::string fmt(double v, const char* f = "%.4g") {
  char b[64];
  std::snprintf(b, sizeof b, f, v);
  return b;
}

std::string rel(double v, double diag) { return fmt(100.0 * v / diag, "%.3f"); }

const char* source_name(hvsa::RemeshSource s) { return s == hvsa::RemeshSource::Input ? "input" : "projected"; }
const char* placement_name(hvsa::RemeshPlacement p) {
  return p == hvsa::RemeshPlacement::Quadric ? "quadric" : "proxies";
}
const char* cost_name(hvsa::RemeshCost c) {
  return c == hvsa::RemeshCost::Quadric          ? "quadric"
         : c == hvsa::RemeshCost::ProxyDeviation ? "proxy deviation"
                                                 : "combined";
}

}  // namespace

int main(int argc, char** argv) {
  std::string output;
  bool variants = false;
  for (int i = 1; i < argc; ++i) {
    if (!std::strcmp(argv[i], "--output") && i + 1 < argc) output = argv[++i];
    else if (!std::strcmp(argv[i], "--variants")) variants = true;
    else {
      std::fprintf(stderr, "usage: remesh_compare [--output FILE.md] [--variants]\n");
      return 2;
    }
  }
  const std::vector<Case> cases = {
      {"rocker-arm.off", 500, {{false, 150}, {false, 75}, {false, 30}, {true, 30}}},
      {"fandisk.off", 168, {{false, 24}, {true, 24}}},
      {"mech-holes-shark.off", 500, {{false, 30}, {true, 30}}},
      {"anchor_dense.off", 500, {{false, 30}, {true, 30}}},
      {"couplingdown.off", 500, {{false, 30}, {true, 30}}},
  };
  const hvsa::RemeshOptions defaults;
  std::ostringstream md;
  md << "Errors against the input, in % of its bounding-box diagonal: Hausdorff (H) and RMS, "
        "from `hvsa::measure_distance` (200k area samples per side plus vertices and edge "
        "midpoints). Segmentations under L2,1 (the paper's default) and L2. CGAL VSA mesh: CGAL "
        "5.5's Variational_shape_approximation (incremental seeding, run_to_convergence(0.1)) "
        "with its own extract_mesh() defaults, its time including the segmentation. Remeshing with the defaults (decimate the "
        << source_name(defaults.source) << " mesh, " << placement_name(defaults.placement)
        << " placement, " << cost_name(defaults.cost) << " cost, F = " << defaults.boundary_factor
        << " on boundaries); QEM is plain Garland–Heckbert (`hvsa simplify`).\n\n"
        << "| mesh | method | k | triangles | H % | RMS % | H (abs) | projection H % | "
           "projection RMS % | segment s | remesh s |\n"
        << "|---|---|---:|---:|---:|---:|---:|---:|---:|---:|---:|\n";
  std::ostringstream var;
  var << "| mesh | proxies | source | placement | cost | F boundary | triangles | H % | RMS % |\n"
      << "|---|---|---|---|---|---:|---:|---:|---:|\n";
  for (const Case& c : cases) {
    const std::string path = find(c.file);
    if (path.empty()) {
      md << "| " << c.file << " | not found (../shared or data/cgal) | | | | | | | | | |\n";
      std::fprintf(stderr, "remesh_compare: %s not found, skipped\n", c.file.c_str());
      continue;
    }
    const hvsa::Mesh mesh = hvsa::read_mesh(path);
    const double diag = hvsa::bounding_box_diagonal(mesh);
    // The L2,1 segmentations at the case's smallest k, remeshed again below
    // to the triangle count of CGAL's VSA mesh.
    std::vector<std::pair<std::string, hvsa::Result>> smallest;
    for (const auto metric : {hvsa::Metric::L21, hvsa::Metric::L2})
    for (const auto& [hybrid, k] : c.runs) {
      const char* metric_name = metric == hvsa::Metric::L21 ? "L2,1" : "L2";
      double seg_s = 0;
      const hvsa::Result r = segment(mesh, hybrid, k, metric, seg_s);
      if (metric == hvsa::Metric::L21 && k == c.runs.back().second)
        smallest.emplace_back(hybrid ? "hybrid L2,1" : "planar L2,1", r);
      const hvsa::Mesh projected = hvsa::project_vertices(mesh, r);
      const hvsa::DistanceReport pe = hvsa::measure_distance(mesh, projected);
      auto t = Clock::now();
      hvsa::RemeshOptions ro;
      ro.target_faces = c.faces;
      const hvsa::RemeshResult rm = hvsa::remesh(mesh, r, ro);
      const double rm_s = since(t);
      const hvsa::DistanceReport e = hvsa::measure_distance(mesh, rm.mesh);
      md << "| " << c.file << " | " << (hybrid ? "hybrid " : "planar ") << metric_name << " | "
         << k << " | "
         << rm.mesh.num_faces() << " | " << rel(e.hausdorff, diag) << " | " << rel(e.rms, diag)
         << " | " << fmt(e.hausdorff) << " | " << rel(pe.hausdorff, diag) << " | "
         << rel(pe.rms, diag) << " | " << fmt(seg_s, "%.2f") << " | " << fmt(rm_s, "%.2f")
         << " |\n";
      std::fprintf(stderr, "%s %s %s k=%d: %zu tris, H %.4g%%\n", c.file.c_str(),
                   hybrid ? "hybrid" : "planar", metric_name, k, rm.mesh.num_faces(), 100 * e.hausdorff / diag);
      if (!variants) continue;
      // The variants matter where the proxies fit; L2,1 as in the paper.
      if ((!hybrid && k != 150) || metric != hvsa::Metric::L21) continue;
      for (auto src : {hvsa::RemeshSource::Input, hvsa::RemeshSource::Projected})
        for (auto pl : {hvsa::RemeshPlacement::Quadric, hvsa::RemeshPlacement::OnProxies})
          for (auto cost : {hvsa::RemeshCost::Quadric, hvsa::RemeshCost::ProxyDeviation,
                            hvsa::RemeshCost::Combined})
          for (double bf : {100.0, 1.0}) {
            hvsa::RemeshOptions vo;
            vo.target_faces = c.faces;
            vo.source = src;
            vo.placement = pl;
            vo.cost = cost;
            vo.boundary_factor = bf;
            const hvsa::RemeshResult v = hvsa::remesh(mesh, r, vo);
            const hvsa::DistanceReport ve = hvsa::measure_distance(mesh, v.mesh);
            var << "| " << c.file << " | " << (hybrid ? "hybrid " : "planar ") << k << " | "
                << source_name(src) << " | " << placement_name(pl) << " | " << cost_name(cost)
                << " | " << bf
                << " | " << v.mesh.num_faces() << " | " << rel(ve.hausdorff, diag) << " | "
                << rel(ve.rms, diag) << " |\n";
          }
    }
    // CGAL's planar VSA mesh at the smallest k of the case, and QEM at its count.
    {
      const int k = c.runs.back().second;
      const auto tc = Clock::now();
      const hvsa::Mesh cg = bench::cgal_vsa_mesh(path, k);
      const double cg_s = since(tc);
      if (cg.num_faces() > 0) {
        const hvsa::DistanceReport ce = hvsa::measure_distance(mesh, cg);
        const hvsa::Mesh cq = hvsa::simplify_qem(mesh, cg.num_faces());
        const hvsa::DistanceReport cqe = hvsa::measure_distance(mesh, cq);
        md << "| " << c.file << " | CGAL VSA L2,1 mesh | " << k << " | " << cg.num_faces() << " | "
           << rel(ce.hausdorff, diag) << " | " << rel(ce.rms, diag) << " | " << fmt(ce.hausdorff)
           << " | | | | " << fmt(cg_s, "%.2f") << " |\n";
        md << "| " << c.file << " | QEM at CGAL's count | | " << cq.num_faces() << " | "
           << rel(cqe.hausdorff, diag) << " | " << rel(cqe.rms, diag) << " | " << fmt(cqe.hausdorff)
           << " | | | | |\n";
        for (const auto& [name, r] : smallest) {
          hvsa::RemeshOptions ro;
          ro.target_faces = cg.num_faces();
          const hvsa::RemeshResult rm = hvsa::remesh(mesh, r, ro);
          const hvsa::DistanceReport e = hvsa::measure_distance(mesh, rm.mesh);
          md << "| " << c.file << " | " << name << " at CGAL's count | " << k << " | "
             << rm.mesh.num_faces() << " | " << rel(e.hausdorff, diag) << " | " << rel(e.rms, diag)
             << " | " << fmt(e.hausdorff) << " | | | | |\n";
        }
      } else {
        md << "| " << c.file << " | CGAL VSA L2,1 mesh | " << k << " | failed | | | | | | | |\n";
      }
    }
    const auto t = Clock::now();
    const hvsa::Mesh q = hvsa::simplify_qem(mesh, c.faces);
    const double q_s = since(t);
    const hvsa::DistanceReport qe = hvsa::measure_distance(mesh, q);
    md << "| " << c.file << " | QEM | | " << q.num_faces() << " | " << rel(qe.hausdorff, diag)
       << " | " << rel(qe.rms, diag) << " | " << fmt(qe.hausdorff) << " | | | | "
       << fmt(q_s, "%.2f") << " |\n";
    std::fprintf(stderr, "%s QEM: %zu tris, H %.4g%%\n", c.file.c_str(), q.num_faces(),
                 100 * qe.hausdorff / diag);
  }
  std::string text = md.str();
  if (variants) text += "\n### Remesher variants\n\n" + var.str();
  if (output.empty()) std::fputs(text.c_str(), stdout);
  else std::ofstream(output) << text;
  return 0;
}
