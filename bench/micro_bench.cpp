// Micro-benchmarks of the hot loops (Google Benchmark): one Lloyd step
// (seeds, flooding, refit, energy) on a real mesh, per face.
#include <benchmark/benchmark.h>

#include <cstdlib>
#include <filesystem>
#include <string>

#include "hvsa/approximate.h"
#include "hvsa/io.h"

namespace {

std::string mesh_path() {
  const char* env = std::getenv("HVSA_BENCH_MESH");
  if (env && *env) return env;
  return std::string(HVSA_SOURCE_DIR) + "/data/cgal/data/meshes/fandisk.off";
}

void BM_LloydStep(benchmark::State& state) {
  const std::string path = mesh_path();
  if (!std::filesystem::exists(path)) {
    state.SkipWithError(("missing mesh " + path + " (run scripts/setup.sh)").c_str());
    return;
  }
  const hvsa::Mesh mesh = hvsa::read_mesh(path);
  hvsa::Options options;
  options.proxies = static_cast<int>(state.range(0));
  options.metric = state.range(1) ? hvsa::Metric::L2 : hvsa::Metric::L21;
  hvsa::HybridVsa vsa(mesh, options);
  vsa.initialize_seeds();
  for (auto _ : state) benchmark::DoNotOptimize(vsa.step());
  // Inverted rate of faces/1e6 per iteration: microseconds per face per step.
  state.counters["us_per_face"] = benchmark::Counter(
      static_cast<double>(mesh.num_faces()) / 1e6,
      benchmark::Counter::kIsIterationInvariantRate | benchmark::Counter::kInvert);
  state.SetLabel(std::filesystem::path(path).filename().string());
}
BENCHMARK(BM_LloydStep)->Args({24, 0})->Args({150, 0})->Args({24, 1})->Unit(benchmark::kMillisecond);

}  // namespace

BENCHMARK_MAIN();
