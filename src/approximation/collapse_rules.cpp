// One collapse: where its vertex goes and at what cost (plan), whether it
// keeps the surface sound (legal), and the places tried when it does not.
#include <algorithm>
#include <cmath>

#include "approximation/decimator.h"

namespace hvsa::detail::collapse {

Labels Decimator::scan(int v, std::vector<int>& ring, std::vector<std::uint32_t>& mark,
                       std::vector<int>& count, std::uint32_t tag) const {
  ring.clear();
  Labels labels;
  for_each_face(v, [&](int f) {
    if (structure_) labels.add(region_[f]);
    for (int w : tri_[f]) {
      if (w == v) continue;
      if (mark[w] != tag) {
        mark[w] = tag;
        count[w] = 0;
        ring.push_back(w);
      }
      ++count[w];
    }
  });
  // An edge with other than two triangles is a border (or non-manifold).
  for (int w : ring)
    if (count[w] != 2) {
      labels.add(kFeature);
      break;
    }
  return labels;
}

Labels Decimator::labels_of(int v) {
  return scan(v, scratch_.ring_b, scratch_.mark_b, scratch_.count_b, scratch_.next_tag());
}

Plan Decimator::plan(int a, int b, Scratch& s) const {
  Plan p;
  // A locked vertex keeps every edge (block_collapse.h): collapses into it
  // would make fans from the block's edge across its inside, which the
  // whole mesh's collapse, moving that edge too, does not make.
  if (locked(a) || locked(b)) return p;
  const std::uint32_t tag = s.next_tag();
  const Labels la = scan(a, s.ring_a, s.mark_a, s.count_a, tag);
  const Labels lb = scan(b, s.ring_b, s.mark_b, s.count_b, tag);
  if (s.mark_a[b] != tag) return p;  // no longer an edge
  const Quadric q = quadric_[a] + quadric_[b];
  const Eigen::Vector3d& pa = position_[a];
  const Eigen::Vector3d& pb = position_[b];

  // Status of each end and of the edge itself (the regions on its sides).
  Status sa = kInterior, sb = kInterior;
  Labels edge;
  if (structure_) {
    sa = status_of(la);
    sb = status_of(lb);
    for_each_face(a, [&](int f) {
      const auto& t = tri_[f];
      if (t[0] == b || t[1] == b || t[2] == b) edge.add(region_[f]);
    });
    if (s.count_a[b] != 2) edge.add(kFeature);
  }

  // `around`: where the minimiser starts from, and stays in the directions
  // the quadric leaves free (the edge midpoint, or the end that must stay on
  // a region boundary: on a plane a boundary vertex would otherwise wander
  // into the region).
  auto free_position = [&](const Labels* where, const Eigen::Vector3d* around = nullptr) {
    const Eigen::Vector3d mid = 0.5 * (pa + pb);
    Eigen::Vector3d x = q.minimiser(around ? *around : mid);
    // Safeguard: the truncated solve may land worse than an end.
    double best = q(x);
    if (around) {
      if (const double e = q(*around); e < best) best = e, x = *around;
    } else {
      for (const Eigen::Vector3d& y : {pa, pb, mid})
        if (const double e = q(y); e < best) best = e, x = y;
    }
    if (options_.place && where) {
      int ids[2];
      int n = 0;
      for (int i = 0; i < where->count && n < 2; ++i)
        if (where->id[i] != kFeature) ids[n++] = where->id[i];
      if (n > 0) {
        const Eigen::Vector3d y = options_.place(ids, n, x + centre_) - centre_;
        if (y.allFinite() && q(y) <= options_.placement_slack * best + 1e-300) x = y;
      }
    }
    return x;
  };

  if (!structure_) {
    p.removed = a, p.kept = b, p.free = true;
    p.position = free_position(nullptr);
  } else if (sa == kInterior && sb == kInterior) {
    // Inside one region: anywhere.
    p.removed = a, p.kept = b, p.free = true;
    p.position = free_position(&la);
  } else if (sa == kBoundary && sb == kBoundary) {
    // Along a boundary only: the same two regions, and the edge lies on it.
    if (!la.same_set(lb) || !edge.same_set(la)) return p;
    p.removed = a, p.kept = b, p.free = true;
    p.position = free_position(&la);
    p.factor = factor(kBoundary);
  } else if (sa == kAnchor && sb == kAnchor) {
    return p;  // anchors never move
  } else {
    // Into the end of higher status, which keeps its status (and its place
    // when pinned).
    const bool a_stays = sa > sb;
    const Labels& moving = a_stays ? lb : la;
    const Labels& staying = a_stays ? la : lb;
    const Status moving_status = a_stays ? sb : sa;
    if (moving_status == kBoundary) {
      if (!edge.same_set(moving)) return p;
      for (int i = 0; i < moving.count; ++i)
        if (!staying.contains(moving.id[i])) return p;
    }
    p.removed = a_stays ? b : a;
    p.kept = a_stays ? a : b;
    p.factor = factor(moving_status);
    const Status staying_status = a_stays ? sa : sb;
    if (staying_status == kAnchor ? options_.pin_anchors : options_.pin_boundaries) {
      p.position = position_[p.kept];
    } else {
      p.free = true;
      p.keep_end = true;
      p.position = free_position(&staying, &position_[p.kept]);
    }
  }
  if (structure_ && options_.factor_of_either_vertex) p.factor = std::max(factor(sa), factor(sb));
  // Among collapses of (nearly) equal error, as on a plane, the shorter edge
  // first: no fan grows without bound and the triangles keep their shape.
  p.tie = 1e-9 * q.weight() * (pa - pb).squaredNorm();
  p.cost = q(p.position) * p.factor + p.tie;
  p.allowed = p.position.allFinite() && std::isfinite(p.cost);
  return p;
}

double Decimator::estimate(int a, int b) const {
  const Quadric q = quadric_[a] + quadric_[b];
  const Eigen::Vector3d& pa = position_[a];
  const Eigen::Vector3d& pb = position_[b];
  const Eigen::Vector3d mid = 0.5 * (pa + pb);
  double best = std::min({q(q.minimiser(mid)), q(pa), q(pb), q(mid)});
  // plan() gives the same where the vertex may go anywhere at factor 1 (the
  // common case, and every collapse of `hvsa simplify`); where it keeps an
  // end, places the vertex on a proxy or solves around the kept end, its
  // error is seldom less. Its factor is one of these. A key above the
  // planned cost only lets the collapse come up a little late.
  const double least_factor =
      structure_ ? std::min({1.0, options_.boundary_factor, options_.anchor_factor}) : 1.0;
  return least_factor * best + 1e-9 * q.weight() * (pa - pb).squaredNorm();
}

bool Decimator::legal(const Plan& p) {
  const int u = p.removed, v = p.kept;
  const std::uint32_t tag = scratch_.next_tag();
  scan(u, scratch_.ring_a, scratch_.mark_a, scratch_.count_a, tag);
  scan(v, scratch_.ring_b, scratch_.mark_b, scratch_.count_b, tag);
  if (scratch_.mark_a[v] != tag) return false;
  const int shared = scratch_.count_a[v];  // triangles on the edge

  // Link condition: the common neighbours are exactly the opposite corners
  // of the edge's triangles, else the collapse glues two sheets together.
  int common = 0;
  for (int w : scratch_.ring_b)
    if (w != u && scratch_.mark_a[w] == tag) ++common;
  if (common != shared) return false;
  // Two borders joined by an inner edge would pinch into a non-manifold vertex.
  if (shared == 2) {
    bool u_border = false, v_border = false;
    for (int w : scratch_.ring_a) u_border = u_border || scratch_.count_a[w] != 2;
    for (int w : scratch_.ring_b) v_border = v_border || scratch_.count_b[w] != 2;
    if (u_border && v_border) return false;
  }

  // Triangles that stay: none may fold, fall to (nearly) zero area, or be
  // the last of its component; a triangle of u whose other corners are both
  // common neighbours would close a tetrahedron onto a double triangle.
  const double cos_limit = options_.min_normal_cosine;
  int survivors = 0;
  bool ok = true;
  auto check = [&](int f, int moved) {
    if (!ok) return;
    const auto& t = tri_[f];
    const int other = moved == u ? v : u;
    if (t[0] == other || t[1] == other || t[2] == other) return;  // on the edge
    ++survivors;
    std::array<Eigen::Vector3d, 3> c{position_[t[0]], position_[t[1]], position_[t[2]]};
    const Eigen::Vector3d before = (c[1] - c[0]).cross(c[2] - c[0]);
    for (int i = 0; i < 3; ++i)
      if (t[i] == moved) c[i] = p.position;
    const Eigen::Vector3d after = (c[1] - c[0]).cross(c[2] - c[0]);
    const double longest2 = std::max({(c[1] - c[0]).squaredNorm(), (c[2] - c[1]).squaredNorm(),
                                      (c[0] - c[2]).squaredNorm()});
    const double an = after.norm();
    if (!(an > 1e-8 * longest2)) {
      ok = false;
      return;
    }
    const double bn = before.norm();
    if (bn > 0 && before.dot(after) < cos_limit * bn * an) ok = false;
    if (moved == u) {
      // (u, a, b) becomes (v, a, b): refused when that triangle exists
      // already (a tetrahedron would close onto a double triangle).
      int corner[2], n = 0;
      for (int w : t)
        if (w != u && scratch_.mark_b[w] == tag && n < 2) corner[n++] = w;
      if (n == 2)
        for_each_face(v, [&](int g) {
          const auto& s = tri_[g];
          const bool has_a = s[0] == corner[0] || s[1] == corner[0] || s[2] == corner[0];
          const bool has_b = s[0] == corner[1] || s[1] == corner[1] || s[2] == corner[1];
          if (has_a && has_b) ok = false;
        });
    }
  };
  for_each_face(u, [&](int f) { check(f, u); });
  for_each_face(v, [&](int f) { check(f, v); });
  if (!ok || survivors == 0) return false;
  // The edge's triangles vanish: the corner opposite the edge must keep each
  // of their regions in a triangle of its own, or it silently leaves that
  // region (an anchor whose third region touched it by one triangle would
  // become a boundary vertex, then collapse away).
  if (structure_)
    for_each_face(u, [&](int f) {
      const auto& t = tri_[f];
      if (!ok || !(t[0] == v || t[1] == v || t[2] == v)) return;
      const int c = t[0] != u && t[0] != v ? t[0] : t[1] != u && t[1] != v ? t[1] : t[2];
      bool kept = false;
      for_each_face(c, [&](int g) {
        const auto& w = tri_[g];
        const bool on_edge = (w[0] == u || w[1] == u || w[2] == u) && (w[0] == v || w[1] == v || w[2] == v);
        kept = kept || (!on_edge && region_[g] == region_[f]);
      });
      ok = kept;
    });
  return ok;
}

bool Decimator::fallback(Plan& p) {
  // Only a free placement has alternatives: a collapse into a vertex of
  // higher status has its place.
  if (!p.free) return false;
  const Quadric q = quadric_[p.removed] + quadric_[p.kept];
  const Eigen::Vector3d ends[3] = {position_[p.kept], position_[p.removed],
                                   0.5 * (position_[p.kept] + position_[p.removed])};
  std::array<std::pair<double, int>, 3> order;
  const int count = p.keep_end ? 1 : 3;
  for (int i = 0; i < count; ++i) order[i] = {q(ends[i]), i};
  std::sort(order.begin(), order.begin() + count);
  for (int k = 0; k < count; ++k) {
    const auto [error, i] = order[k];
    Plan alt = p;
    alt.position = ends[i];
    alt.cost = error * p.factor + p.tie;
    if (legal(alt)) {
      p = alt;
      return true;
    }
  }
  return false;
}

}  // namespace hvsa::detail::collapse
