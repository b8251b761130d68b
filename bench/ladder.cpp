#include "ladder.h"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <cstddef>
#include <limits>
#include <random>
#include <stdexcept>
#include <vector>

#include "hvsa/io.h"
#include "text_file.h"

namespace bench {

hvsa::Mesh subdivide_midpoint(const hvsa::Mesh& mesh) {
  const std::size_t nf = mesh.num_faces();
  const std::size_t nv = mesh.num_vertices();
  if (nv + 3 * nf > std::size_t(std::numeric_limits<int>::max()))
    throw std::length_error("subdivide_midpoint: too many vertices for int indices");
  // Every corner's edge (its vertex to the next one) as a sorted key, sorted
  // once: equal keys are one edge, whatever the number of its triangles.
  struct Corner {
    std::uint64_t key;
    std::uint32_t corner;  // 3 f + i: edge from vertex i to vertex i+1 of face f
  };
  std::vector<Corner> corners;
  corners.reserve(3 * nf);
  for (std::size_t f = 0; f < nf; ++f)
    for (int i = 0; i < 3; ++i) {
      const auto a = std::uint32_t(mesh.triangles[f][std::size_t(i)]);
      const auto b = std::uint32_t(mesh.triangles[f][std::size_t((i + 1) % 3)]);
      if (a == b) continue;  // zero-length edge: its midpoint is its vertex
      const std::uint64_t key = (std::uint64_t(std::min(a, b)) << 32) | std::max(a, b);
      corners.push_back({key, std::uint32_t(3 * f + std::size_t(i))});
    }
  std::sort(corners.begin(), corners.end(),
            [](const Corner& x, const Corner& y) { return x.key < y.key; });

  hvsa::Mesh out;
  std::vector<int> midpoint(3 * nf, -1);
  std::size_t edges = 0;
  for (std::size_t i = 0; i < corners.size(); ++i)
    if (i == 0 || corners[i].key != corners[i - 1].key) ++edges;
  out.positions.reserve(nv + edges);
  out.positions.assign(mesh.positions.begin(), mesh.positions.end());
  for (std::size_t i = 0; i < corners.size(); ++i) {
    if (i == 0 || corners[i].key != corners[i - 1].key) {
      const auto a = std::size_t(corners[i].key >> 32), b = std::size_t(corners[i].key & 0xffffffffu);
      out.positions.push_back(0.5 * (mesh.positions[a] + mesh.positions[b]));
    }
    midpoint[corners[i].corner] = int(out.positions.size() - 1);
  }
  out.triangles.resize(4 * nf);
  for (std::size_t f = 0; f < nf; ++f) {
    const auto& t = mesh.triangles[f];
    int m[3];
    for (std::size_t i = 0; i < 3; ++i) {
      const int id = midpoint[3 * f + i];
      m[i] = id >= 0 ? id : t[i];  // zero-length edge
    }
    // m[0] on edge t0-t1, m[1] on t1-t2, m[2] on t2-t0; same orientation.
    out.triangles[4 * f + 0] = {t[0], m[0], m[2]};
    out.triangles[4 * f + 1] = {m[0], t[1], m[1]};
    out.triangles[4 * f + 2] = {m[2], m[1], t[2]};
    out.triangles[4 * f + 3] = {m[0], m[1], m[2]};
  }
  return out;
}

hvsa::Mesh subdivide_midpoint(const hvsa::Mesh& mesh, int levels) {
  hvsa::Mesh out;
  out.positions = mesh.positions;
  out.triangles = mesh.triangles;
  for (int l = 0; l < levels; ++l) out = subdivide_midpoint(out);
  return out;
}

hvsa::Mesh add_gaussian_noise(const hvsa::Mesh& mesh, double sigma_relative, std::uint64_t seed) {
  hvsa::Mesh out = mesh;
  const double sigma = sigma_relative * hvsa::bounding_box_diagonal(mesh);
  std::mt19937_64 rng(seed);
  const auto uniform = [&rng] { return double(rng() >> 11) * 0x1.0p-53; };  // [0, 1)
  constexpr double two_pi = 6.283185307179586476925286766559;
  double spare = 0;
  bool has_spare = false;
  const auto gaussian = [&]() {
    if (has_spare) {
      has_spare = false;
      return spare;
    }
    const double r = std::sqrt(-2.0 * std::log(1.0 - uniform()));  // 1 - u in (0, 1]
    const double a = two_pi * uniform();
    spare = r * std::sin(a);
    has_spare = true;
    return r * std::cos(a);
  };
  for (auto& p : out.positions)
    for (int i = 0; i < 3; ++i) p[i] += sigma * gaussian();
  return out;
}

hvsa::Mesh two_components(const hvsa::Mesh& mesh, double gap_relative) {
  hvsa::Mesh out;
  if (mesh.positions.empty()) return out;
  double lo = mesh.positions[0].x(), hi = lo;
  for (const auto& p : mesh.positions) {
    lo = std::min(lo, p.x());
    hi = std::max(hi, p.x());
  }
  const Eigen::Vector3d shift((1.0 + gap_relative) * (hi - lo), 0, 0);
  const int nv = int(mesh.num_vertices());
  out.positions.reserve(2 * mesh.num_vertices());
  out.positions.assign(mesh.positions.begin(), mesh.positions.end());
  for (const auto& p : mesh.positions) out.positions.push_back(p + shift);
  out.triangles.reserve(2 * mesh.num_faces());
  out.triangles.assign(mesh.triangles.begin(), mesh.triangles.end());
  for (const auto& t : mesh.triangles) out.triangles.push_back({t[0] + nv, t[1] + nv, t[2] + nv});
  return out;
}

void write_off(const std::string& path, const hvsa::Mesh& mesh) {
  std::string s;
  s.reserve(64 * mesh.num_vertices() + 32 * mesh.num_faces() + 64);
  char buf[64];
  const auto put = [&](auto v) {
    const auto r = std::to_chars(buf, buf + sizeof buf, v);
    s.append(buf, r.ptr);
  };
  s += "OFF\n";
  put(mesh.num_vertices());
  s += ' ';
  put(mesh.num_faces());
  s += " 0\n";
  for (const auto& p : mesh.positions) {
    put(p.x());
    s += ' ';
    put(p.y());
    s += ' ';
    put(p.z());
    s += '\n';
  }
  for (const auto& t : mesh.triangles) {
    s += "3 ";
    put(t[0]);
    s += ' ';
    put(t[1]);
    s += ' ';
    put(t[2]);
    s += '\n';
  }
  bench::write_text_file(path, s);
}

}  // namespace bench
