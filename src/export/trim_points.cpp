#include "trim_points.h"

#include <algorithm>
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

}  // namespace hvsa::step_export
