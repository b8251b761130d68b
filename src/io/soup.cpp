#include "io/soup.h"

#include <CGAL/Polygon_mesh_processing/orient_polygon_soup.h>
#include <CGAL/Polygon_mesh_processing/repair_polygon_soup.h>
#include <CGAL/Polygon_mesh_processing/triangulate_hole.h>

#include <algorithm>
#include <cstdint>
#include <iterator>
#include <tuple>
#include <utility>

namespace hvsa::io {
namespace {

namespace PMP = CGAL::Polygon_mesh_processing;

struct OrientationLog {
  std::vector<char> reversed;                               // per polygon of the oriented soup
  std::vector<std::pair<std::size_t, std::size_t>> copies;  // (vertex, its copy)
};

struct OrientationVisitor : PMP::Default_orientation_visitor {
  OrientationLog* log = nullptr;
  void polygon_orientation_reversed(std::size_t polygon) {
    if (log) log->reversed[polygon] ^= 1;
  }
  void duplicated_vertex(std::size_t vertex, std::size_t copy) {
    if (log) log->copies.emplace_back(vertex, copy);
  }
};

std::size_t find_root(std::vector<std::size_t>& parent, std::size_t i) {
  while (parent[i] != i) i = parent[i] = parent[parent[i]];
  return i;
}

}  // namespace

void weld(Soup& soup) {
  // Most files have no repeated point: found by one sort, and CGAL's merge
  // (a std::map of all points) is skipped.
  std::vector<std::size_t> order(soup.points.size());
  for (std::size_t i = 0; i < order.size(); ++i) order[i] = i;
  auto less = [&](std::size_t a, std::size_t b) {
    const Point &p = soup.points[a], &q = soup.points[b];
    return std::make_tuple(p.x(), p.y(), p.z()) < std::make_tuple(q.x(), q.y(), q.z());
  };
  std::sort(order.begin(), order.end(), less);
  bool repeated = false;
  for (std::size_t i = 1; i < order.size() && !repeated; ++i)
    repeated = !less(order[i - 1], order[i]);
  if (repeated) PMP::merge_duplicate_points_in_polygon_soup(soup.points, soup.polygons);
}

namespace {

// A polygon that repeats a vertex: CGAL's orientation leaves it out.
bool repeats_a_vertex(const Polygon& polygon) {
  if (polygon.size() == 3) return polygon[0] == polygon[1] || polygon[1] == polygon[2] || polygon[0] == polygon[2];
  Polygon sorted = polygon;
  std::sort(sorted.begin(), sorted.end());
  return std::adjacent_find(sorted.begin(), sorted.end()) != sorted.end();
}

// Every edge used once, or twice in opposite directions: no directed edge
// used twice (a third use would repeat a direction). Then CGAL's
// orientation would reverse nothing, and its copies of non-manifold
// vertices are undone below anyway. The common case; sorted 64-bit keys
// (the indices are below 2^31) where the tuples below took a second on a
// million triangles.
bool already_oriented(const Soup& soup) {
  std::vector<std::uint64_t> directed;
  directed.reserve(3 * soup.polygons.size());
  for (const Polygon& polygon : soup.polygons) {
    if (repeats_a_vertex(polygon)) continue;
    for (std::size_t k = 0; k < polygon.size(); ++k)
      directed.push_back(std::uint64_t(polygon[k]) << 32 | std::uint64_t(polygon[(k + 1) % polygon.size()]));
  }
  std::sort(directed.begin(), directed.end());
  return std::adjacent_find(directed.begin(), directed.end()) == directed.end();
}

}  // namespace

void orient(Soup& soup) {
  if (already_oriented(soup)) return;
  std::vector<std::size_t> original;  // position in soup.polygons of each oriented polygon
  std::vector<Polygon> polygons;
  for (std::size_t f = 0; f < soup.polygons.size(); ++f) {
    if (repeats_a_vertex(soup.polygons[f])) continue;
    original.push_back(f);
    polygons.push_back(soup.polygons[f]);
  }
  if (polygons.empty()) return;

  // An edge use: (smaller vertex, larger vertex, polygon, runs upwards).
  using EdgeUse = std::tuple<std::size_t, std::size_t, std::size_t, bool>;
  std::vector<EdgeUse> edges;
  auto collect_edges = [&] {
    edges.clear();
    for (std::size_t p = 0; p < polygons.size(); ++p) {
      const Polygon& polygon = polygons[p];
      for (std::size_t k = 0; k < polygon.size(); ++k) {
        const std::size_t u = polygon[k], v = polygon[(k + 1) % polygon.size()];
        edges.emplace_back(std::min(u, v), std::max(u, v), p, u < v);
      }
    }
    std::sort(edges.begin(), edges.end());
  };
  const std::size_t vertex_count = soup.points.size();
  OrientationLog log;
  log.reversed.assign(polygons.size(), 0);
  OrientationVisitor visitor;
  visitor.log = &log;
  PMP::orient_polygon_soup(soup.points, polygons, CGAL::parameters::visitor(visitor));

  std::vector<std::size_t> copy_of(soup.points.size() - vertex_count);
  for (const auto& [vertex, copy] : log.copies) copy_of[copy - vertex_count] = vertex;
  for (Polygon& polygon : polygons)
    for (std::size_t& v : polygon)
      if (v >= vertex_count) v = copy_of[v - vertex_count];
  soup.points.resize(vertex_count);

  // Components of polygons glued along edges used exactly twice, in opposite
  // directions.
  collect_edges();
  std::vector<std::size_t> parent(polygons.size());
  for (std::size_t p = 0; p < parent.size(); ++p) parent[p] = p;
  for (std::size_t i = 0; i < edges.size();) {
    std::size_t j = i;
    while (j < edges.size() && std::get<0>(edges[j]) == std::get<0>(edges[i]) &&
           std::get<1>(edges[j]) == std::get<1>(edges[i]))
      ++j;
    if (j - i == 2 && std::get<3>(edges[i]) != std::get<3>(edges[i + 1]))
      parent[find_root(parent, std::get<2>(edges[i]))] =
          find_root(parent, std::get<2>(edges[i + 1]));
    i = j;
  }
  std::vector<std::size_t> total(polygons.size(), 0), reversed(polygons.size(), 0);
  for (std::size_t p = 0; p < polygons.size(); ++p) {
    const std::size_t root = find_root(parent, p);
    ++total[root];
    reversed[root] += log.reversed[p] ? 1 : 0;
  }
  for (std::size_t p = 0; p < polygons.size(); ++p) {
    const std::size_t root = find_root(parent, p);
    if (2 * reversed[root] > total[root]) std::reverse(polygons[p].begin(), polygons[p].end());
    soup.polygons[original[p]] = std::move(polygons[p]);
  }
}

// ---------------------------------------------------------------------------
// Triangulation.

namespace {
Eigen::Vector3d to_eigen(const Point& p) { return Eigen::Vector3d(p.x(), p.y(), p.z()); }
}  // namespace

void triangulate(const Soup& soup, Mesh& mesh) {
  mesh.positions.reserve(soup.points.size());
  for (const Point& p : soup.points) mesh.positions.push_back(to_eigen(p));
  mesh.triangles.reserve(soup.polygons.size());
  std::vector<int> source;
  source.reserve(soup.polygons.size());
  const auto add = [&](std::size_t a, std::size_t b, std::size_t c, std::size_t face) {
    mesh.triangles.push_back({static_cast<int>(a), static_cast<int>(b), static_cast<int>(c)});
    source.push_back(static_cast<int>(face));
  };
  for (std::size_t f = 0; f < soup.polygons.size(); ++f) {
    const Polygon& p = soup.polygons[f];
    if (p.size() == 4) {
      // Quad: cut along the diagonal that stays inside (the two halves face the
      // same way); when both or neither do (convex or warped quad), along the
      // shorter one.
      const auto& x = mesh.positions;
      const Eigen::Vector3d &a = x[p[0]], &b = x[p[1]], &c = x[p[2]], &d = x[p[3]];
      const bool ac_inside = (b - a).cross(c - a).dot((c - a).cross(d - a)) > 0;
      const bool bd_inside = (c - b).cross(d - b).dot((d - b).cross(a - b)) > 0;
      const bool use_ac =
          ac_inside != bd_inside ? ac_inside : (c - a).squaredNorm() <= (d - b).squaredNorm();
      if (use_ac) {
        add(p[0], p[1], p[2], f);
        add(p[0], p[2], p[3], f);
      } else {
        add(p[1], p[2], p[3], f);
        add(p[1], p[3], p[0], f);
      }
    } else if (p.size() == 3 || p.size() > 200) {
      // Triangle, or (for the rare huge polygon, where the optimal search is
      // cubic) a fan from the first vertex.
      for (std::size_t k = 1; k + 1 < p.size(); ++k) add(p[0], p[k], p[k + 1], f);
    } else {
      // CGAL's optimal polyline triangulation (least worst dihedral angle,
      // then least area): for a planar polygon, convex or not, a triangle
      // outside it would fold over, so the result lies inside. Falls back to
      // a fan if it does not give n − 2 triangles.
      std::vector<Point> ring;
      ring.reserve(p.size());
      for (std::size_t v : p) ring.push_back(soup.points[v]);
      std::vector<CGAL::Triple<int, int, int>> tris;
      try {
        CGAL::Polygon_mesh_processing::triangulate_hole_polyline(ring, std::back_inserter(tris));
      } catch (const std::exception&) {
        tris.clear();
      }
      if (tris.size() == p.size() - 2) {
        for (const auto& t : tris) add(p[t.first], p[t.second], p[t.third], f);
      } else {
        for (std::size_t k = 1; k + 1 < p.size(); ++k) add(p[0], p[k], p[k + 1], f);
      }
    }
  }
  mesh.input_face_count = soup.polygons.size();
  if (mesh.triangles.size() != soup.polygons.size()) mesh.source_face = std::move(source);
}

}  // namespace hvsa::io
