// Samples of a surface for measure_distance (rules in distance.cpp).
#include "measure/surface_samples.h"

#include <algorithm>
#include <cmath>
#include <utility>

#include "detail/splitmix.h"
#include "hvsa/errors.h"

namespace hvsa::detail {
namespace {

std::uint64_t mix(std::uint64_t a, std::uint64_t b) { return SplitMix(a ^ SplitMix(b).next()).next(); }

}  // namespace

Surface::Surface(const Mesh& mesh) {
  static_cast<CentredGeometry&>(data) = centred_geometry(mesh);
  data.triangles = mesh.triangles;
  for (std::size_t f = 0; f < data.area.size(); ++f)
    if (data.area[f] > 0) faces.push_back(static_cast<int>(f));
  if (faces.empty()) throw InputError("mesh has no face of positive area");
}

Samples sample(const Surface& s, std::size_t count, std::uint64_t seed, std::uint64_t which) {
  Samples out;
  std::vector<char> used(s.data.positions.size(), 0);
  std::vector<std::pair<int, int>> edges;
  edges.reserve(3 * s.faces.size());
  for (int f : s.faces) {
    const auto& t = s.data.triangles[f];
    for (int k = 0; k < 3; ++k) {
      used[t[k]] = 1;
      edges.emplace_back(std::min(t[k], t[(k + 1) % 3]), std::max(t[k], t[(k + 1) % 3]));
    }
  }
  std::sort(edges.begin(), edges.end());
  edges.erase(std::unique(edges.begin(), edges.end()), edges.end());
  out.points.reserve(s.data.positions.size() + edges.size() + count);
  out.face.reserve(count);
  out.uv.reserve(count);
  for (std::size_t v = 0; v < used.size(); ++v)
    if (used[v]) {
      out.points.push_back(s.data.positions[v]);
      out.source.push_back({int(v), int(v)});
    }
  // A surface with more vertices than area samples is dense enough that its
  // edge midpoints add nothing the vertices miss (and they would be three
  // fifths of the queries of a mesh of a million triangles).
  if (count == 0 || out.points.size() <= count)
    for (const auto& [u, v] : edges) {
      out.points.push_back(0.5 * (s.data.positions[u] + s.data.positions[v]));
      out.source.push_back({u, v});
    }
  out.first_area_sample = out.points.size();
  if (count == 0) return out;

  double total = 0;
  for (int f : s.faces) total += s.data.area[f];
  const double per_area = double(count) / total;
  const std::uint64_t surface_seed = mix(seed, which);
  const double offset = SplitMix(surface_seed).uniform();
  double before = 0;  // area of the faces already visited
  std::size_t placed = 0;
  for (std::size_t i = 0; i < s.faces.size(); ++i) {
    const int f = s.faces[i];
    before += s.data.area[f];
    // The last face takes what rounding left, so that exactly `count` are placed.
    const std::size_t upto = i + 1 == s.faces.size()
                                 ? count
                                 : std::min(count, std::size_t(std::floor(before * per_area + offset)));
    if (upto <= placed) continue;
    SplitMix rng(mix(surface_seed, std::uint64_t(f) + 1));
    const Eigen::Vector3d &a = s.corner(f, 0), &b = s.corner(f, 1), &c = s.corner(f, 2);
    for (; placed < upto; ++placed) {
      // Uniform in the triangle: fold the unit square onto it.
      double u = rng.uniform(), v = rng.uniform();
      if (u + v > 1) {
        u = 1 - u;
        v = 1 - v;
      }
      out.points.push_back(a + u * (b - a) + v * (c - a));
      out.face.push_back(f);
      out.uv.push_back({u, v});
    }
  }
  return out;
}

}  // namespace hvsa::detail
