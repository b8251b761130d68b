#include "support/shapes.h"

#include <cmath>
#include <map>
#include <set>

#include <fstream>
#include <cmath>
#include <iomanip>
#include <random>

namespace hvsa::test {

void add_grid_triangles(Mesh& m, int first, int columns, int rows) {
  auto id = [&](int i, int j) { return first + j * (columns + 1) + i; };
  for (int j = 0; j < rows; ++j)
    for (int i = 0; i < columns; ++i) {
      m.triangles.push_back({id(i, j), id(i + 1, j), id(i + 1, j + 1)});
      m.triangles.push_back({id(i, j), id(i + 1, j + 1), id(i, j + 1)});
    }
}

Mesh plane_grid(int n, const Eigen::Vector3d& origin, const Eigen::Vector3d& u,
                const Eigen::Vector3d& v) {
  Mesh m;
  for (int j = 0; j <= n; ++j)
    for (int i = 0; i <= n; ++i)
      m.positions.push_back(origin + u * (double(i) / n) + v * (double(j) / n));
  add_grid_triangles(m, 0, n, n);
  return m;
}

Mesh concatenate(const Mesh& a, const Mesh& b) {
  Mesh m = a;
  const int off = static_cast<int>(a.positions.size());
  m.positions.insert(m.positions.end(), b.positions.begin(), b.positions.end());
  for (auto t : b.triangles) m.triangles.push_back({t[0] + off, t[1] + off, t[2] + off});
  return m;
}

Mesh translated(Mesh m, const Eigen::Vector3d& offset) {
  for (auto& p : m.positions) p += offset;
  return m;
}

Mesh voxel_solid(const std::vector<std::array<int, 3>>& cells, int n) {
  using V = Eigen::Vector3d;
  std::set<std::array<int, 3>> occupied(cells.begin(), cells.end());
  // Each side of a unit cell as a grid whose u × v points outwards, with the
  // neighbour it faces.
  struct Side {
    V origin, u, v;
    std::array<int, 3> step;
  };
  const Side sides[6] = {
      {V(0, 0, 0), V(0, 1, 0), V(1, 0, 0), {0, 0, -1}}, {V(0, 0, 1), V(1, 0, 0), V(0, 1, 0), {0, 0, 1}},
      {V(0, 0, 0), V(1, 0, 0), V(0, 0, 1), {0, -1, 0}}, {V(0, 1, 0), V(0, 0, 1), V(1, 0, 0), {0, 1, 0}},
      {V(0, 0, 0), V(0, 0, 1), V(0, 1, 0), {-1, 0, 0}}, {V(1, 0, 0), V(0, 1, 0), V(0, 0, 1), {1, 0, 0}},
  };
  Mesh m;
  for (const auto& c : cells)
    for (const Side& side : sides) {
      const std::array<int, 3> next{c[0] + side.step[0], c[1] + side.step[1], c[2] + side.step[2]};
      if (occupied.count(next)) continue;
      const V corner(c[0], c[1], c[2]);
      m = concatenate(m, plane_grid(n, corner + side.origin, side.u, side.v));
    }
  // Weld: grid points have coordinates in multiples of 1/n.
  std::map<std::array<long long, 3>, int> index;
  std::vector<int> remap(m.positions.size());
  std::vector<V> unique;
  for (std::size_t i = 0; i < m.positions.size(); ++i) {
    const V& p = m.positions[i];
    const std::array<long long, 3> key{std::llround(p.x() * n), std::llround(p.y() * n), std::llround(p.z() * n)};
    auto [it, added] = index.emplace(key, int(unique.size()));
    if (added) unique.push_back(p);
    remap[i] = it->second;
  }
  for (auto& t : m.triangles)
    for (int& v : t) v = remap[v];
  m.positions = unique;
  return m;
}

Mesh slab_with_holes(int holes, int n) {
  std::vector<std::array<int, 3>> cells;
  for (int i = 0; i < 2 * holes + 1; ++i)
    for (int j = 0; j < 3; ++j)
      if (!(j == 1 && i % 2 == 1)) cells.push_back({i, j, 0});
  return voxel_solid(cells, n);
}

Mesh cube(int n, bool open_top) {
  using V = Eigen::Vector3d;
  // Each side as a grid whose u × v points outwards.
  struct Side {
    V origin, u, v;
  };
  const Side sides[6] = {
      {V(0, 0, 0), V(0, 1, 0), V(1, 0, 0)},  // z = 0, normal -z
      {V(0, 0, 1), V(1, 0, 0), V(0, 1, 0)},  // z = 1, normal +z
      {V(0, 0, 0), V(1, 0, 0), V(0, 0, 1)},  // y = 0, normal -y
      {V(0, 1, 0), V(0, 0, 1), V(1, 0, 0)},  // y = 1, normal +y
      {V(0, 0, 0), V(0, 0, 1), V(0, 1, 0)},  // x = 0, normal -x
      {V(1, 0, 0), V(0, 1, 0), V(0, 0, 1)},  // x = 1, normal +x
  };
  Mesh m;
  for (int s = 0; s < 6; ++s) {
    if (open_top && s == 1) continue;
    m = concatenate(m, plane_grid(n, sides[s].origin, sides[s].u, sides[s].v));
  }
  // Weld the duplicated edge vertices (exact coordinates on the grid).
  std::vector<int> remap(m.positions.size());
  std::vector<Eigen::Vector3d> unique;
  for (std::size_t i = 0; i < m.positions.size(); ++i) {
    int found = -1;
    for (std::size_t j = 0; j < unique.size(); ++j)
      if ((unique[j] - m.positions[i]).squaredNorm() < 1e-24) {
        found = static_cast<int>(j);
        break;
      }
    if (found < 0) {
      found = static_cast<int>(unique.size());
      unique.push_back(m.positions[i]);
    }
    remap[i] = found;
  }
  for (auto& t : m.triangles)
    for (int& v : t) v = remap[v];
  m.positions = unique;
  return m;
}

Mesh sphere_cap(const Eigen::Vector3d& center, double radius, double theta_max, int rings,
                int sectors) {
  Mesh m;
  m.positions.push_back(center + Eigen::Vector3d(0, 0, radius));
  for (int i = 1; i <= rings; ++i) {
    const double th = theta_max * i / rings;
    for (int j = 0; j < sectors; ++j) {
      const double ph = 2 * M_PI * j / sectors;
      m.positions.push_back(center + radius * Eigen::Vector3d(std::sin(th) * std::cos(ph),
                                                              std::sin(th) * std::sin(ph), std::cos(th)));
    }
  }
  auto id = [&](int i, int j) { return 1 + (i - 1) * sectors + (j % sectors); };
  for (int j = 0; j < sectors; ++j) m.triangles.push_back({0, id(1, j), id(1, j + 1)});
  for (int i = 1; i < rings; ++i)
    for (int j = 0; j < sectors; ++j) {
      m.triangles.push_back({id(i, j), id(i + 1, j), id(i + 1, j + 1)});
      m.triangles.push_back({id(i, j), id(i + 1, j + 1), id(i, j + 1)});
    }
  return m;
}

Mesh torus_patch(const Torus& t, double u0, double u1, int nu, double v0, double v1, int nv, double sigma,
                 unsigned seed) {
  const bool wrap_u = std::abs(u1 - u0 - 2 * M_PI) < 1e-12, wrap_v = std::abs(v1 - v0 - 2 * M_PI) < 1e-12;
  const int cu = wrap_u ? nu : nu + 1, cv = wrap_v ? nv : nv + 1;
  const Eigen::Vector3d e1 = t.axis.unitOrthogonal(), e2 = t.axis.cross(e1);
  std::mt19937 rng(seed);
  std::normal_distribution<double> noise(0, 1);
  Mesh m;
  for (int j = 0; j < cv; ++j)
    for (int i = 0; i < cu; ++i) {
      const double u = u0 + (u1 - u0) * i / nu, v = v0 + (v1 - v0) * j / nv;
      const Eigen::Vector3d radial = std::cos(u) * e1 + std::sin(u) * e2;
      const Eigen::Vector3d n = std::cos(v) * radial + std::sin(v) * t.axis;
      Eigen::Vector3d p = t.center + t.major_radius * radial + t.minor_radius * n;
      if (sigma > 0) p += sigma * noise(rng) * n;
      m.positions.push_back(p);
    }
  auto id = [&](int i, int j) { return (j % cv) * cu + (i % cu); };
  for (int j = 0; j < nv; ++j)
    for (int i = 0; i < nu; ++i) {
      m.triangles.push_back({id(i, j), id(i + 1, j), id(i + 1, j + 1)});
      m.triangles.push_back({id(i, j), id(i + 1, j + 1), id(i, j + 1)});
    }
  return m;
}

Mesh cylinder_strip(double radius, double angle, double length, int around, int along) {
  Mesh m;
  for (int j = 0; j <= along; ++j)
    for (int i = 0; i <= around; ++i) {
      const double ph = angle * i / around;
      m.positions.push_back(Eigen::Vector3d(radius * std::cos(ph), radius * std::sin(ph),
                                            length * j / along));
    }
  add_grid_triangles(m, 0, around, along);
  return m;
}

Mesh transformed(Mesh m, const Eigen::Matrix3d& R, double scale, const Eigen::Vector3d& t) {
  for (auto& p : m.positions) p = scale * (R * p) + t;
  return m;
}

Mesh with_noise(Mesh m, double sigma, unsigned seed) {
  std::mt19937 rng(seed);
  std::normal_distribution<double> n(0, sigma);
  for (auto& p : m.positions) p += Eigen::Vector3d(n(rng), n(rng), n(rng));
  return m;
}

Mesh with_normal_noise(Mesh m, double sigma, unsigned seed) {
  std::vector<Eigen::Vector3d> normal(m.positions.size(), Eigen::Vector3d::Zero());
  for (const auto& t : m.triangles) {
    const Eigen::Vector3d n =
        (m.positions[t[1]] - m.positions[t[0]]).cross(m.positions[t[2]] - m.positions[t[0]]);
    for (int i = 0; i < 3; ++i) normal[t[i]] += n;
  }
  std::mt19937 rng(seed);
  std::normal_distribution<double> d(0, sigma);
  for (std::size_t v = 0; v < m.positions.size(); ++v) {
    const double length = normal[v].norm();
    const double offset = d(rng);
    if (length > 0) m.positions[v] += offset / length * normal[v];
  }
  return m;
}

void write_off(const std::string& path, const Mesh& m) {
  std::ofstream out(path);
  out << "OFF\n" << m.positions.size() << ' ' << m.triangles.size() << " 0\n";
  out << std::setprecision(17);
  for (const auto& p : m.positions) out << p.x() << ' ' << p.y() << ' ' << p.z() << '\n';
  for (const auto& t : m.triangles) out << "3 " << t[0] << ' ' << t[1] << ' ' << t[2] << '\n';
}

int edges_not_shared_by_two(const Mesh& m) {
  std::map<std::pair<int, int>, int> uses;
  for (const auto& t : m.triangles)
    for (int i = 0; i < 3; ++i) {
      const auto [a, b] = std::minmax(t[i], t[(i + 1) % 3]);
      ++uses[{a, b}];
    }
  int bad = 0;
  for (const auto& [edge, n] : uses) bad += n != 2;
  return bad;
}

}  // namespace hvsa::test
