#include "hvsa/approximate.h"

#include <chrono>

#include "detail/adjacency.h"
#include "hvsa/face_data.h"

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

Result approximate(const Mesh& mesh, const Options& options) {
  using Clock = std::chrono::steady_clock;
  auto seconds = [](Clock::time_point a, Clock::time_point b) {
    return std::chrono::duration<double>(b - a).count();
  };
  const auto t0 = Clock::now();
  HybridVsa vsa(mesh, options);
  const auto t1 = Clock::now();
  vsa.initialize_seeds();
  const auto t2 = Clock::now();
  const bool converged = vsa.run_to_convergence(options.max_iterations);
  const auto t3 = Clock::now();
  // Teleport until three attempts in a row fail to lower the energy.
  const int attempts = options.max_teleports < 0 ? options.proxies : options.max_teleports;
  for (int a = 0, failures = 0; a < attempts && failures < 3; ++a)
    failures = vsa.teleport() ? 0 : failures + 1;
  const auto t4 = Clock::now();
  Result r = vsa.result();
  r.converged = converged;
  r.seconds_setup = seconds(t0, t1);
  r.seconds_seeding = seconds(t1, t2);
  r.seconds_lloyd = seconds(t2, t3);
  r.seconds_teleport = seconds(t3, t4);
  return r;
}

}  // namespace hvsa
