// Hybrid vs planar engine on the same meshes and k (issue: hybrid proxies):
// final energy of each under L2 and L2,1, regions per type, and the
// hybrid/planar time ratio, side by side in one run.
#include <algorithm>
#include <chrono>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <map>
#include <sstream>
#include <string>
#include <vector>

#include "bench_meshes.h"
#include "hvsa/approximate.h"
#include "hvsa/io.h"

namespace {

using Clock = std::chrono::steady_clock;

struct Row {
  std::string file;
  int k;
};


struct Run {
  hvsa::Result result;
  double seconds;
};

Run run(const hvsa::Mesh& mesh, int k, hvsa::Metric metric, bool hybrid, int repeat,
        int teleport_batch = 0) {
  hvsa::Options o;
  o.proxies = k;
  o.metric = metric;
  o.teleport_batch = teleport_batch;
  if (!hybrid) o.primitives = hvsa::Primitives::only({hvsa::ProxyType::Plane});
  std::vector<double> times;
  Run r;
  for (int i = 0; i < repeat; ++i) {
    const auto t0 = Clock::now();
    r.result = hvsa::approximate(mesh, o);
    times.push_back(std::chrono::duration<double>(Clock::now() - t0).count());
  }
  r.seconds = bench::median(times);
  return r;
}

std::string types(const hvsa::Result& r) {
  std::map<std::string, int> n;
  for (const auto& g : r.regions) ++n[std::string(hvsa::type_name(g.proxy))];
  std::ostringstream out;
  out << n["plane"] << '/' << n["sphere"] << '/' << n["cylinder"] << '/' << n["blend"];
  return out.str();
}

}  // namespace

int main(int argc, char** argv) {
  int repeat = 1, batch = 4;
  std::string output;
  for (int i = 1; i < argc; ++i) {
    const std::string a = argv[i];
    if (a == "--repeat" && i + 1 < argc) repeat = std::max(1, std::atoi(argv[++i]));
    else if (a == "--output" && i + 1 < argc) output = argv[++i];
    else if (a == "--teleport-batch" && i + 1 < argc) batch = std::max(0, std::atoi(argv[++i]));
    else {
      std::fprintf(stderr, "usage: hybrid_compare [--repeat N] [--output FILE] [--teleport-batch B (0: skip)]\n");
      return 2;
    }
  }
  const std::vector<Row> rows = {{"fandisk.off", 24},        {"fandisk.off", 150},
                                 {"mech-holes-shark.off", 30}, {"mech-holes-shark.off", 200},
                                 {"rocker-arm.off", 30},      {"rocker-arm.off", 200},
                                 {"bunny00.off", 30},         {"bunny00.off", 200}};
  std::ostringstream md;
  if (batch > 0)
    md << "Batched: the hybrid run again with `Options::teleport_batch = " << batch
       << "` (`--teleport-batch " << batch << "`: the first teleports of each phase in batches of k/"
       << batch << ", halved when one fails), as ratios to the default hybrid run.\n\n";
  md << "| mesh | faces | k | metric | planar E | hybrid E | hybrid/planar E | planar s | hybrid s "
        "| hybrid/planar t | hybrid types p/s/c/b | batched/hybrid E | batched/hybrid t |\n"
        "|---|---:|---:|---|---:|---:|---:|---:|---:|---:|---|---:|---:|\n";
  for (const Row& row : rows) {
    const std::string path = bench::find_mesh(row.file);
    if (path.empty()) {
      std::fprintf(stderr, "missing: %s\n", row.file.c_str());
      md << "| " << row.file << " | | " << row.k << " | | missing | | | | | | | | |\n";
      continue;
    }
    const hvsa::Mesh mesh = hvsa::read_mesh(path);
    for (hvsa::Metric metric : {hvsa::Metric::L2, hvsa::Metric::L21}) {
      const Run p = run(mesh, row.k, metric, false, repeat);
      const Run h = run(mesh, row.k, metric, true, repeat);
      char batched[64] = " | |";
      if (batch > 0) {
        const Run b = run(mesh, row.k, metric, true, repeat, batch);
        std::snprintf(batched, sizeof batched, " %.3f | %.2f |", b.result.partition_energy / h.result.partition_energy,
                      b.seconds / h.seconds);
      }
      char line[512];
      std::snprintf(line, sizeof line,
                    "| %s | %zu | %d | %s | %.6g | %.6g | %.3f | %.3f | %.3f | %.2f | %s |%s\n",
                    row.file.c_str(), mesh.num_faces(), row.k, metric == hvsa::Metric::L2 ? "L2" : "L2,1",
                    p.result.partition_energy, h.result.partition_energy, h.result.partition_energy / p.result.partition_energy, p.seconds,
                    h.seconds, h.seconds / p.seconds, types(h.result).c_str(), batched);
      md << line;
      std::fputs(line, stdout);
      std::fflush(stdout);
    }
  }
  if (!output.empty()) std::ofstream(output) << md.str();
  return 0;
}
