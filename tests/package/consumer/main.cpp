// Approximates a unit cube by six proxies through the installed hvsa and
// writes them as a STEP shell.
#include <hvsa/hvsa.h>
#include <hvsa/step.h>
#include <iostream>

int main(int argc, char** argv) {
  hvsa::Mesh cube;
  for (int i = 0; i < 8; ++i) cube.positions.emplace_back(i & 1, (i >> 1) & 1, (i >> 2) & 1);
  cube.triangles = {{0, 2, 1}, {1, 2, 3}, {4, 5, 6}, {5, 7, 6}, {0, 1, 4}, {1, 5, 4},
                    {2, 6, 3}, {3, 6, 7}, {0, 4, 2}, {2, 4, 6}, {1, 3, 5}, {3, 7, 5}};
  hvsa::Options options;
  options.proxies = 6;
  const hvsa::Result result = hvsa::approximate(cube, options);
  const hvsa::StepReport step = hvsa::write_step(cube, result.labels, result.regions, argc > 1 ? argv[1] : "cube.step");
  std::cout << "regions " << result.regions.size() << " energy " << result.energy << " trimmed " << step.trimmed
            << " free_edges " << step.free_edges << "\n";
  return result.regions.size() == 6 && result.energy < 1e-20 && step.trimmed == 6 && step.free_edges == 0 ? 0 : 1;
}
