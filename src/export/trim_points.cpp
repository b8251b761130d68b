#include "trim_points.h"

#include <algorithm>
#include <cmath>
#include <utility>

namespace hvsa::step_export {

std::vector<int> kept_points(const std::vector<gp_Pnt>& p, bool closed, double trim_tolerance) {
  const int n = static_cast<int>(p.size());
  std::vector<char> keep(n, 0);
  keep[0] = keep[n - 1] = 1;
  // A span's farthest point from its chord (-1 when none is farther than `above`).
  auto farthest = [&](int a, int b, double above) {
    const gp_XYZ d = p[b].XYZ() - p[a].XYZ();
    const double len2 = d.SquareModulus();
    int far = -1;
    for (int i = a + 1; i < b; ++i) {
      const gp_XYZ w = p[i].XYZ() - p[a].XYZ();
      const double s = len2 > 0 ? std::clamp(w.Dot(d) / len2, 0.0, 1.0) : 0.0;
      const double dist = (w - d * s).Modulus();
      if (dist > above) above = dist, far = i;
    }
    return far;
  };
  // A chain keeps a point besides its ends, and a closed one two, so that
  // no loop or pair of chains between the same corners collapses.
  std::vector<std::pair<int, int>> spans;
  if (closed && n >= 4) {
    const int a = n / 3, b = (2 * n) / 3;
    keep[a] = keep[b] = 1;
    spans = {{0, a}, {a, b}, {b, n - 1}};
  } else if (const int far = farthest(0, n - 1, -1); far > 0) {
    keep[far] = 1;
    spans = {{0, far}, {far, n - 1}};
  }
  while (!spans.empty()) {
    const auto [a, b] = spans.back();
    spans.pop_back();
    const int far = farthest(a, b, trim_tolerance);
    if (far < 0) continue;
    keep[far] = 1;
    spans.push_back({a, far});
    spans.push_back({far, b});
  }
  std::vector<int> kept;
  for (int i = 0; i < n; ++i)
    if (keep[i]) kept.push_back(i);
  return kept;
}

std::vector<double> boundary_trim_tolerances(const Mesh& mesh, const std::vector<RegionBoundary>& boundaries,
                                             const std::vector<double>& region_area, double floor,
                                             double edge_fraction) {
  // See the header: twice the typical zigzag, a tenth of area / boundary length.
  constexpr double kZigzags = 2.0, kAreaShare = 0.1;
  std::vector<double> tolerance(mesh.num_vertices(), 0.0);
  std::vector<char> seen(mesh.num_vertices(), 0);
  std::vector<double> lengths, offsets;
  for (std::size_t r = 0; r < boundaries.size(); ++r) {
    lengths.clear();
    offsets.clear();
    for (const Loop& loop : boundaries[r].loops)
      for (const Chain& c : loop.chains)
        for (std::size_t i = 0; i + 1 < c.vertices.size(); ++i) {
          const Eigen::Vector3d& a = mesh.positions[c.vertices[i]];
          const Eigen::Vector3d& b = mesh.positions[c.vertices[i + 1]];
          lengths.push_back((b - a).norm());
          if (i + 3 < c.vertices.size()) {
            // The zigzag: the third difference across the chord of four
            // points is 8h for points h off a line to either side in turn,
            // and nearly 0 on a smooth curve (a circle's second differences
            // turn slowly); along the chord it only says the spacing varies.
            const Eigen::Vector3d& q = mesh.positions[c.vertices[i + 2]];
            const Eigen::Vector3d& r = mesh.positions[c.vertices[i + 3]];
            const Eigen::Vector3d chord = r - a;
            Eigen::Vector3d d3 = r - 3 * q + 3 * b - a;
            const double len2 = chord.squaredNorm();
            if (len2 > 0) d3 -= (d3.dot(chord) / len2) * chord;
            offsets.push_back(d3.norm() / 8);
          }
        }
    if (lengths.empty()) continue;
    double perimeter = 0;
    for (double l : lengths) perimeter += l;
    const auto mid = lengths.begin() + lengths.size() / 2;
    std::nth_element(lengths.begin(), mid, lengths.end());
    double zig = 0;
    if (!offsets.empty()) {
      const auto m = offsets.begin() + offsets.size() / 2;
      std::nth_element(offsets.begin(), m, offsets.end());
      zig = *m;
    }
    double t = std::min(edge_fraction * *mid, kZigzags * zig);
    if (perimeter > 0 && r < region_area.size()) t = std::min(t, kAreaShare * region_area[r] / perimeter);
    if (!(t > floor)) t = floor;  // also when not finite
    for (const Loop& loop : boundaries[r].loops)
      for (const Chain& c : loop.chains)
        for (int v : c.vertices) {
          tolerance[v] = seen[v] ? std::min(tolerance[v], t) : t;
          seen[v] = 1;
        }
  }
  return tolerance;
}

}  // namespace hvsa::step_export
