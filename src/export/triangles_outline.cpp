#include "triangles_outline.h"

#include <CGAL/Boolean_set_operations_2.h>
#include <CGAL/Exact_predicates_exact_constructions_kernel.h>
#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Polygon_set_2.h>

#include <cmath>
#include <map>

namespace hvsa::step_export {
namespace {

using Kernel = CGAL::Exact_predicates_exact_constructions_kernel;
using Point = Kernel::Point_2;
using Polygon = CGAL::Polygon_2<Kernel>;
using PolygonWithHoles = CGAL::Polygon_with_holes_2<Kernel>;

std::vector<Eigen::Vector2d> to_loop(const Polygon& p) {
  std::vector<Eigen::Vector2d> out;
  out.reserve(p.size());
  for (auto it = p.vertices_begin(); it != p.vertices_end(); ++it)
    out.emplace_back(CGAL::to_double(it->x()), CGAL::to_double(it->y()));
  return out;
}

using Loop = std::vector<Eigen::Vector2d>;

double signed_area(const Loop& l) {
  double a = 0;
  for (std::size_t i = 0; i < l.size(); ++i) {
    const Eigen::Vector2d& p = l[i];
    const Eigen::Vector2d& q = l[(i + 1) % l.size()];
    a += p.x() * q.y() - p.y() * q.x();
  }
  return 0.5 * a;
}

// Angle from a to b clockwise, in (0, 2π].
double clockwise_angle(const Eigen::Vector2d& a, const Eigen::Vector2d& b) {
  double t = std::atan2(a.x() * b.y() - a.y() * b.x(), a.dot(b));  // anticlockwise, (-π, π]
  t = -t;
  if (t <= 0) t += 2 * M_PI;
  return t;
}

// The union's loops may meet at a point (a hole touching the outer loop or
// another hole, the outer loop pinched), which a B-rep face's wires must
// not. The loops are first re-linked there so that each pass through such a
// point bounds one wedge of the area (arriving, the next edge is the first
// leaving one clockwise: the area lies on the left); then each pass moves
// into its own wedge by a hundredth of its shorter edge, which opens the
// point by a sliver. A hole touching the outer loop becomes a bay of it, a
// pinched outer loop two parts. Returns the loops, outer ones anticlockwise.
std::vector<Loop> separate_touching(const std::vector<Loop>& loops) {
  std::map<std::pair<double, double>, int> id;
  std::vector<Eigen::Vector2d> point;
  auto vertex = [&](const Eigen::Vector2d& p) {
    auto [it, fresh] = id.emplace(std::make_pair(p.x(), p.y()), static_cast<int>(point.size()));
    if (fresh) point.push_back(p);
    return it->second;
  };
  std::vector<std::pair<int, int>> edges;  // directed, the area on the left
  for (const Loop& l : loops)
    for (std::size_t i = 0; i < l.size(); ++i) edges.emplace_back(vertex(l[i]), vertex(l[(i + 1) % l.size()]));
  std::vector<std::vector<int>> leaving(point.size());
  for (std::size_t e = 0; e < edges.size(); ++e) leaving[edges[e].first].push_back(static_cast<int>(e));
  std::vector<Loop> out;
  std::vector<char> used(edges.size(), 0);
  for (std::size_t start = 0; start < edges.size(); ++start) {
    if (used[start]) continue;
    std::vector<int> ids;
    for (int e = static_cast<int>(start); !used[e];) {
      used[e] = 1;
      ids.push_back(edges[e].first);
      const int p = edges[e].second;
      const Eigen::Vector2d back = point[edges[e].first] - point[p];
      int next = -1;
      double best = 1e300;
      for (int o : leaving[p]) {
        if (used[o] && o != static_cast<int>(start)) continue;
        const double t = clockwise_angle(back, point[edges[o].second] - point[p]);
        if (t < best) best = t, next = o;
      }
      if (next < 0) break;  // cannot happen on closed loops
      e = next;
    }
    if (ids.size() < 3) continue;
    // Each pass through a point met more than once moves into its wedge.
    std::vector<int> passes(point.size(), 0);
    for (int v : ids) ++passes[v];
    Loop l;
    const std::size_t n = ids.size();
    for (std::size_t i = 0; i < n; ++i) {
      const Eigen::Vector2d& p = point[ids[i]];
      if (leaving[ids[i]].size() < 2) {
        l.push_back(p);
        continue;
      }
      const Eigen::Vector2d a = point[ids[(i + n - 1) % n]] - p, b = point[ids[(i + 1) % n]] - p;
      const double la = a.norm(), lb = b.norm();
      // The wedge runs from b anticlockwise to a.
      const double angle = 2 * M_PI - clockwise_angle(b, a) ;
      const double wedge = angle <= 0 ? angle + 2 * M_PI : angle;
      const double c = std::cos(wedge / 2), s = std::sin(wedge / 2);
      const Eigen::Vector2d u = b / lb;
      const Eigen::Vector2d into(c * u.x() - s * u.y(), s * u.x() + c * u.y());
      l.push_back(p + 0.01 * std::min(la, lb) * into);
    }
    out.push_back(std::move(l));
  }
  return out;
}

}  // namespace

TrianglesOutline triangles_outline(std::span<const Eigen::Vector2d> corners) {
  TrianglesOutline out;
  std::vector<Polygon> pieces;
  pieces.reserve(corners.size() / 3);
  for (std::size_t t = 0; t + 2 < corners.size(); t += 3) {
    Polygon p;
    for (int j = 0; j < 3; ++j) {
      const Eigen::Vector2d& x = corners[t + j];
      if (!x.allFinite()) {
        out.problem = "a corner without parameters";
        return out;
      }
      p.push_back(Point(x.x(), x.y()));
    }
    // The triangle's own orientation: Polygon_2::orientation() requires a
    // simple polygon, which a triangle seen edge-on is not.
    const CGAL::Orientation o = CGAL::orientation(p[0], p[1], p[2]);
    if (o == CGAL::COLLINEAR) continue;  // no area: a wall seen edge-on
    if (o == CGAL::CLOCKWISE) p.reverse_orientation();
    pieces.push_back(std::move(p));
  }
  if (pieces.empty()) {
    out.problem = "the triangles have no area in the surface's parameters";
    return out;
  }
  CGAL::Polygon_set_2<Kernel> set;
  set.join(pieces.begin(), pieces.end());
  std::vector<PolygonWithHoles> parts;
  set.polygons_with_holes(std::back_inserter(parts));
  // The part of largest area (its outer loop less its holes).
  double total = 0, best_area = -1;
  std::size_t best = 0;
  for (std::size_t i = 0; i < parts.size(); ++i) {
    if (parts[i].is_unbounded()) continue;
    double a = CGAL::to_double(parts[i].outer_boundary().area());
    for (auto h = parts[i].holes_begin(); h != parts[i].holes_end(); ++h) a += CGAL::to_double(h->area());
    total += a;
    if (a > best_area) best_area = a, best = i;
  }
  if (!(best_area > 0)) {
    out.problem = "the outline has no area";
    return out;
  }
  std::vector<Loop> loops{to_loop(parts[best].outer_boundary())};
  for (auto h = parts[best].holes_begin(); h != parts[best].holes_end(); ++h) loops.push_back(to_loop(*h));
  loops = separate_touching(loops);
  // A pinched outer loop is now two: the largest, and the holes inside it.
  std::size_t outer = 0;
  for (std::size_t i = 1; i < loops.size(); ++i)
    if (signed_area(loops[i]) > signed_area(loops[outer])) outer = i;
  const CGAL::Polygon_2<CGAL::Exact_predicates_inexact_constructions_kernel> ring = [&] {
    CGAL::Polygon_2<CGAL::Exact_predicates_inexact_constructions_kernel> r;
    for (const Eigen::Vector2d& p : loops[outer]) r.push_back({p.x(), p.y()});
    return r;
  }();
  out.loops.push_back(loops[outer]);
  double kept = signed_area(loops[outer]);
  for (std::size_t i = 0; i < loops.size(); ++i) {
    if (i == outer || signed_area(loops[i]) >= 0) continue;
    const Eigen::Vector2d m = 0.5 * (loops[i][0] + loops[i][1]);  // a hole's edge midpoint: off the outer loop
    if (ring.bounded_side({m.x(), m.y()}) != CGAL::ON_BOUNDED_SIDE) continue;
    out.loops.push_back(loops[i]);
    kept += signed_area(loops[i]);
  }
  out.kept_share = kept / total;
  return out;
}

}  // namespace hvsa::step_export
