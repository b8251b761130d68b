// Greedy quadric edge collapse on flat arrays. See edge_collapse.h.
//
// Data: triangles as index triples with an alive flag; per vertex a position,
// a quadric, a stamp (bumped whenever the vertex changes) and a list of its
// triangles kept in one flat array (`refs_`), rewritten at its tail when a
// collapse merges two lists and compacted when the dead part grows. Edges
// wait in a heap with the stamps of their ends; an entry whose stamps
// are stale is dropped when it comes up, and its edge comes back with the
// vertex that changed. The heap is 4-ary. An edge refused when it comes up (its neighbourhood
// would fold) is tried again when a neighbour changes, and in a later pass
// over all edges once the heap is empty. No allocation per collapse.
#include "detail/bounding_box.h"
#include "approximation/edge_collapse.h"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <limits>
#include <tbb/blocked_range.h>
#include <tbb/enumerable_thread_specific.h>
#include <tbb/parallel_for.h>
#include <tbb/parallel_sort.h>

#include "detail/quaternary_heap.h"

#include "approximation/quadric.h"

namespace hvsa::detail {
namespace {

constexpr int kFeature = -1;  // the "region" beyond a border or non-manifold edge

/// Up to three distinct regions around a vertex or an edge (three already
/// make a vertex an anchor), kFeature standing for a border.
struct Labels {
  std::array<int, 3> id{};
  int count = 0;
  void add(int r) {
    for (int i = 0; i < count; ++i)
      if (id[i] == r) return;
    if (count < 3) id[count++] = r;
    else overflow = true;
  }
  bool contains(int r) const {
    for (int i = 0; i < count; ++i)
      if (id[i] == r) return true;
    return false;
  }
  bool same_set(const Labels& o) const {
    if (count != o.count || overflow != o.overflow) return false;
    for (int i = 0; i < count; ++i)
      if (!o.contains(id[i])) return false;
    return true;
  }
  bool overflow = false;
};

enum Status : int { kInterior = 0, kBoundary = 1, kAnchor = 2 };

Status status_of(const Labels& l) {
  return l.count <= 1 ? kInterior : (l.count == 2 && !l.overflow) ? kBoundary : kAnchor;
}

/// A candidate collapse: 16 bytes, four to a cache line in the heap. The
/// stamp is a hash of the two ends' stamps, only a quick filter for stale
/// entries: every entry that passes it is planned again anyway.
struct HeapEntry {
  float cost;
  std::uint32_t stamp;
  int a, b;  // a < b
};

struct HeapBefore {
  // Least cost first; ties in index order, so the result never depends on
  // the heap's internals.
  bool operator()(const HeapEntry& x, const HeapEntry& y) const {
    if (x.cost != y.cost) return x.cost < y.cost;
    if (x.a != y.a) return x.a < y.a;
    return x.b < y.b;
  }
};

/// What collapsing an edge would do.
struct Plan {
  bool allowed = false;
  int removed = -1, kept = -1;  // `removed` merges into `kept`
  Eigen::Vector3d position = Eigen::Vector3d::Zero();
  double cost = 0;
  double factor = 1;  // F: cost = factor × quadric error
  bool free = false;  // the position may be anywhere (not a fixed end)
  double tie = 0;     // small cost added by edge length (plan())
  bool keep_end = false;  // the fallback is the kept end only (a boundary end)
};

class Decimator {
 public:
  Decimator(const Mesh& mesh, const CollapseOptions& options) : options_(options) {
    structure_ = !options.regions.empty();
    build(mesh);
  }

  CollapseResult run();

 private:
  // ---- set-up -------------------------------------------------------------
  void build(const Mesh& mesh);
  void add_constraint_quadrics();

  // ---- neighbourhoods -----------------------------------------------------
  template <typename F>
  void for_each_face(int v, F&& f) const {
    const std::uint32_t s = ref_start_[v], e = s + ref_count_[v];
    for (std::uint32_t i = s; i < e; ++i) {
      const int face = refs_[i];
      if (face_alive_[face]) f(face);
    }
  }
  /// Scans the faces around v: its distinct neighbours into `ring`, with
  /// mark[w] = tag and count[w] = faces shared with v; returns v's labels.
  Labels scan(int v, std::vector<int>& ring, std::vector<std::uint32_t>& mark,
              std::vector<int>& count, std::uint32_t tag) const;
  Labels labels_of(int v);

  // ---- one collapse -------------------------------------------------------
  /// Scratch of the neighbourhood scans: per-vertex marks and counts, and
  /// two rings; one per thread.
  struct Scratch {
    std::vector<std::uint32_t> mark_a, mark_b;
    std::vector<int> count_a, count_b;
    std::vector<int> ring_a, ring_b;
    std::uint32_t tag = 0;
    explicit Scratch(std::size_t vertices = 0)
        : mark_a(vertices, 0), mark_b(vertices, 0), count_a(vertices, 0), count_b(vertices, 0) {}
    /// A tag no mark holds yet (the marks are cleared when it wraps).
    std::uint32_t next_tag() {
      if (++tag == 0) {
        std::fill(mark_a.begin(), mark_a.end(), 0u);
        std::fill(mark_b.begin(), mark_b.end(), 0u);
        tag = 1;
      }
      return tag;
    }
  };
  Plan plan(int a, int b, Scratch& s) const;
  Plan plan(int a, int b) { return plan(a, b, scratch_); }
  void push_all_edges();
  bool legal(const Plan& p);
  bool fallback(Plan& p);
  void apply(const Plan& p);
  void push_edges_of(int v);
  void push(int a, int b);
  void compact_refs();
  CollapseResult extract() const;

  double factor(Status s) const {
    return s == kInterior ? 1.0 : s == kBoundary ? options_.boundary_factor : options_.anchor_factor;
  }

  const CollapseOptions& options_;
  bool structure_ = false;  // the region rules hold (dropped when relaxed)
  bool relaxed_ = false;
  Eigen::Vector3d centre_ = Eigen::Vector3d::Zero();
  double diag2_ = 0;  // squared bounding-box diagonal

  std::vector<Eigen::Vector3d> position_;
  std::vector<Quadric> quadric_;
  std::vector<std::uint32_t> stamp_;
  std::vector<std::uint8_t> vertex_alive_;
  std::vector<std::uint32_t> ref_start_, ref_count_;
  std::vector<int> refs_;
  std::size_t refs_compacted_ = 0;  // size of refs_ after the last compaction

  std::vector<std::array<int, 3>> tri_;
  std::vector<int> region_;
  std::vector<std::uint8_t> face_alive_;
  std::size_t alive_faces_ = 0;

  QuaternaryHeap<HeapEntry, HeapBefore> heap_;
  // Costs as floats in the heap, relative to the mesh's scale so that tiny
  // or huge models keep their digits.
  float key(double cost) const {
    return float(std::min(cost * inverse_cost_scale_, double(std::numeric_limits<float>::max())));
  }
  double inverse_cost_scale_ = 1;
  std::uint32_t stamp_of(int a, int b) const { return stamp_[a] * 0x9e3779b1u ^ stamp_[b]; }

  // Scratch, reused by every collapse.
  Scratch scratch_;
  // One per thread for the parallel planning, kept across passes.
  tbb::enumerable_thread_specific<Scratch> thread_scratch_{[this] { return Scratch(position_.size()); }};
  std::vector<int> neighbours_, neighbours_after_;
  std::vector<std::uint8_t> blocked_;  // has an edge refused since it last changed
  int last_kept_ = -1;
};

// ---------------------------------------------------------------------------

void Decimator::build(const Mesh& mesh) {
  const std::size_t nv = mesh.num_vertices();
  if (nv) {
    const detail::BoundingBox box = detail::bounding_box(mesh.positions);
    centre_ = box.centre();
    diag2_ = (box.hi - box.lo).squaredNorm();
  }
  position_.resize(nv);
  for (std::size_t v = 0; v < nv; ++v) position_[v] = mesh.positions[v] - centre_;

  // Triangles with a repeated vertex carry no surface; exact duplicates
  // (the same three vertices) would pin their edges forever.
  std::vector<std::pair<std::array<int, 3>, int>> keyed;
  keyed.reserve(mesh.num_faces());
  for (std::size_t f = 0; f < mesh.num_faces(); ++f) {
    const auto& t = mesh.triangles[f];
    if (t[0] == t[1] || t[1] == t[2] || t[0] == t[2]) continue;
    std::array<int, 3> key = t;
    std::sort(key.begin(), key.end());
    keyed.push_back({key, int(f)});
  }
  std::sort(keyed.begin(), keyed.end());
  std::vector<int> kept_faces;
  kept_faces.reserve(keyed.size());
  for (std::size_t i = 0; i < keyed.size(); ++i)
    if (i == 0 || keyed[i].first != keyed[i - 1].first) kept_faces.push_back(keyed[i].second);
  std::sort(kept_faces.begin(), kept_faces.end());  // input order

  tri_.reserve(kept_faces.size());
  if (structure_) region_.reserve(kept_faces.size());
  for (int f : kept_faces) {
    tri_.push_back(mesh.triangles[f]);
    if (structure_) region_.push_back(options_.regions[f]);
  }
  face_alive_.assign(tri_.size(), 1);
  alive_faces_ = tri_.size();

  // Vertex -> triangle lists (CSR), with room to grow at the tail.
  ref_count_.assign(nv, 0);
  for (const auto& t : tri_)
    for (int v : t) ++ref_count_[v];
  ref_start_.assign(nv, 0);
  std::uint32_t sum = 0;
  for (std::size_t v = 0; v < nv; ++v) ref_start_[v] = sum, sum += ref_count_[v];
  refs_.resize(sum);
  std::vector<std::uint32_t> fill(ref_start_);
  for (std::size_t f = 0; f < tri_.size(); ++f)
    for (int v : tri_[f]) refs_[fill[v]++] = int(f);
  refs_.reserve(2 * sum + 1024);
  refs_compacted_ = sum;

  vertex_alive_.assign(nv, 0);
  for (const auto& t : tri_)
    for (int v : t) vertex_alive_[v] = 1;
  stamp_.assign(nv, 0);
  blocked_.assign(nv, 0);
  scratch_ = Scratch(nv);

  // Face quadrics, weighted by area (a face of zero area adds nothing).
  quadric_.assign(nv, Quadric{});
  for (const auto& t : tri_) {
    const Eigen::Vector3d& p0 = position_[t[0]];
    const Eigen::Vector3d n = (position_[t[1]] - p0).cross(position_[t[2]] - p0);
    const double twice_area = n.norm();
    if (!(twice_area > 0)) continue;
    const Eigen::Vector3d u = n / twice_area;
    const Quadric q = Quadric::plane(u, -u.dot(p0), options_.area_weights ? 0.5 * twice_area : 1.0);
    for (int v : t) quadric_[v] += q;
  }
  add_constraint_quadrics();
  // The scale of a cost: the diagonal squared times a vertex's plane weight.
  double weight = 0;
  for (const Quadric& q : quadric_) weight += q.weight();
  const double scale = diag2_ * weight / std::max<std::size_t>(1, nv);
  inverse_cost_scale_ = scale > 0 && std::isfinite(scale) ? 1.0 / scale : 1.0;
}

void Decimator::add_constraint_quadrics() {
  // Every (undirected) edge with its faces: border edges have one, non-manifold
  // ones three or more, region boundaries two of different regions.
  struct HalfEdge {
    std::uint64_t key;
    int face;
  };
  std::vector<HalfEdge> edges;
  edges.reserve(3 * tri_.size());
  for (std::size_t f = 0; f < tri_.size(); ++f)
    for (int i = 0; i < 3; ++i) {
      const std::uint32_t a = tri_[f][i], b = tri_[f][(i + 1) % 3];
      edges.push_back({(std::uint64_t(std::min(a, b)) << 32) | std::max(a, b), int(f)});
    }
  std::sort(edges.begin(), edges.end(), [](const HalfEdge& x, const HalfEdge& y) {
    return x.key != y.key ? x.key < y.key : x.face < y.face;
  });
  for (std::size_t i = 0; i < edges.size();) {
    std::size_t j = i;
    while (j < edges.size() && edges[j].key == edges[i].key) ++j;
    const int a = int(edges[i].key >> 32), b = int(edges[i].key & 0xffffffffu);
    double weight = 0;
    if (j - i != 2) {
      weight = options_.border_weight;
    } else if (structure_ && region_[edges[i].face] != region_[edges[i + 1].face]) {
      weight = options_.region_boundary_weight;
    }
    if (weight > 0) {
      const Eigen::Vector3d e = position_[b] - position_[a];
      const double length2 = e.squaredNorm();
      for (std::size_t k = i; k < j; ++k) {
        const auto& t = tri_[edges[k].face];
        const Eigen::Vector3d n =
            (position_[t[1]] - position_[t[0]]).cross(position_[t[2]] - position_[t[0]]);
        Eigen::Vector3d m = e.cross(n);
        const double norm = m.norm();
        if (!(norm > 0)) continue;
        m /= norm;
        const Quadric q = Quadric::plane(m, -m.dot(position_[a]), options_.area_weights ? weight * length2 : weight);
        quadric_[a] += q;
        quadric_[b] += q;
      }
    }
    i = j;
  }
}

// ---------------------------------------------------------------------------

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
  return ok && survivors > 0;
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

void Decimator::apply(const Plan& p) {
  const int u = p.removed, v = p.kept;
  const std::uint32_t start = std::uint32_t(refs_.size());
  for_each_face(v, [&](int f) {
    const auto& t = tri_[f];
    if (t[0] == u || t[1] == u || t[2] == u) {
      face_alive_[f] = 0;
      --alive_faces_;
    } else {
      refs_.push_back(f);
    }
  });
  for_each_face(u, [&](int f) {
    for (int& w : tri_[f])
      if (w == u) w = v;
    refs_.push_back(f);
  });
  ref_start_[v] = start;
  ref_count_[v] = std::uint32_t(refs_.size()) - start;
  ref_count_[u] = 0;
  position_[v] = p.position;
  quadric_[v] += quadric_[u];
  vertex_alive_[u] = 0;
  ++stamp_[u];
  ++stamp_[v];
}

void Decimator::push(int a, int b) {
  if (a > b) std::swap(a, b);
  const Plan p = plan(a, b);
  if (!p.allowed) return;
  heap_.push({key(p.cost), stamp_of(a, b), a, b});
}

void Decimator::push_edges_of(int v) {
  // scratch_.ring_b is overwritten by plan(); copy v's neighbours first.
  const std::uint32_t tag = scratch_.next_tag();
  std::vector<int>& ring = scratch_.ring_a;
  scan(v, ring, scratch_.mark_a, scratch_.count_a, tag);
  neighbours_.assign(ring.begin(), ring.end());
  for (int w : neighbours_) push(v, w);
  if (v == last_kept_) neighbours_after_.assign(neighbours_.begin(), neighbours_.end());
}

void Decimator::push_all_edges() {
  heap_.clear();
  std::vector<std::pair<int, int>> edges;
  for (std::size_t v = 0; v < position_.size(); ++v) {
    if (!vertex_alive_[v]) continue;
    scan(int(v), scratch_.ring_a, scratch_.mark_a, scratch_.count_a, scratch_.next_tag());
    for (int w : scratch_.ring_a)
      if (int(v) < w) edges.push_back({int(v), w});
  }
  // Planning is read-only: in parallel, each thread with its own scratch;
  // the entries are then sorted into one order whatever the thread count.
  std::vector<HeapEntry> entries(edges.size());
  std::vector<std::uint8_t> allowed(edges.size(), 0);
  tbb::enumerable_thread_specific<Scratch>& scratch = thread_scratch_;
  tbb::parallel_for(tbb::blocked_range<std::size_t>(0, edges.size(), 2048),
                    [&](const tbb::blocked_range<std::size_t>& range) {
                      Scratch& local = scratch.local();
                      for (std::size_t i = range.begin(); i != range.end(); ++i) {
                        const auto [a, b] = edges[i];
                        const Plan p = plan(a, b, local);
                        allowed[i] = p.allowed;
                        entries[i] = {key(p.cost), stamp_of(a, b), a, b};
                      }
                    });
  std::size_t n = 0;
  for (std::size_t i = 0; i < entries.size(); ++i)
    if (allowed[i]) entries[n++] = entries[i];
  entries.resize(n);
  tbb::parallel_sort(entries.begin(), entries.end(), HeapBefore{});
  heap_.reserve(entries.size() + 8 * alive_faces_);
  for (const HeapEntry& e : entries) heap_.push(e);  // in order: no sifting
}

void Decimator::compact_refs() {
  std::vector<int> packed;
  packed.reserve(2 * 3 * alive_faces_ + 1024);
  for (std::size_t v = 0; v < ref_start_.size(); ++v) {
    const std::uint32_t s = ref_start_[v], e = s + ref_count_[v];
    ref_start_[v] = std::uint32_t(packed.size());
    for (std::uint32_t i = s; i < e; ++i)
      if (face_alive_[refs_[i]]) packed.push_back(refs_[i]);
    ref_count_[v] = std::uint32_t(packed.size()) - ref_start_[v];
  }
  refs_.swap(packed);
  refs_compacted_ = refs_.size();
}

CollapseResult Decimator::run() {
  CollapseResult out;
  if (structure_)
    for (std::size_t v = 0; v < position_.size(); ++v)
      if (vertex_alive_[v] && status_of(labels_of(int(v))) == kAnchor) ++out.anchors;

  const std::size_t target = options_.target_faces;
  const bool structure_wanted = structure_;
  std::size_t next_report = alive_faces_;
  const std::size_t report_step = std::max<std::size_t>(1, (alive_faces_ - std::min(alive_faces_, target)) / 100);
  while (alive_faces_ > target) {
    // A pass: every edge once, then collapses until the heap runs dry.
    push_all_edges();
    std::size_t collapsed = 0;
    while (!heap_.empty() && alive_faces_ > target) {
      const HeapEntry e = heap_.pop();
      if (!vertex_alive_[e.a] || !vertex_alive_[e.b] || stamp_of(e.a, e.b) != e.stamp) continue;
      // The ends are as they were, but their neighbourhoods may not be (a
      // region boundary vertex whose last other-region triangle went): plan
      // again, and wait in the heap if that made the collapse dearer.
      const Plan planned = plan(e.a, e.b);
      if (!planned.allowed) continue;
      if (key(planned.cost) > e.cost) {
        heap_.push({key(planned.cost), e.stamp, e.a, e.b});
        continue;
      }
      Plan chosen = planned;
      if (!legal(chosen)) {
        // The optimum folds the fan: the best of the ends and the midpoint
        // that does not (a flat fan's optimum may lie anywhere on its plane,
        // but its vertices are on it too), at its own cost.
        if (!fallback(chosen)) {
          blocked_[e.a] = blocked_[e.b] = 1;
          continue;
        }
        if (key(chosen.cost) > e.cost) {
          heap_.push({key(chosen.cost), e.stamp, e.a, e.b});
          continue;
        }
      }
      const Plan& p = chosen;
      apply(p);
      last_kept_ = p.kept;

      ++collapsed;
      ++out.collapses;
      push_edges_of(p.kept);
      // Edges refused earlier near the collapse may be allowed now.
      for (int w : neighbours_after_)
        if (blocked_[w]) {
          blocked_[w] = 0;
          push_edges_of(w);
        }
      // Geometric growth between compactions keeps them O(1) per collapse.
      if (refs_.size() > 2 * refs_compacted_ + (1u << 16)) compact_refs();
      if (options_.progress && alive_faces_ + report_step <= next_report) {
        next_report = alive_faces_;
        options_.progress(alive_faces_);
      }
    }
    if (collapsed > 0 && !structure_ && structure_wanted) relaxed_ = true;
    if (collapsed == 0) {
      // No collapse is left that keeps the structure: a target the user set
      // is theirs, so the rules give way (and the result says so when that
      // made a difference). Without a target the rules decide where to stop.
      if (!structure_ || target == 0) break;
      structure_ = false;
    }
  }
  if (options_.progress) options_.progress(alive_faces_);
  CollapseResult r = extract();
  r.collapses = out.collapses;
  r.anchors = out.anchors;
  r.target_reached = alive_faces_ <= target;
  r.structure_relaxed = relaxed_;
  return r;
}

CollapseResult Decimator::extract() const {
  CollapseResult out;
  out.centre = centre_;
  std::vector<int> index(position_.size(), -1);
  for (std::size_t f = 0; f < tri_.size(); ++f) {
    if (!face_alive_[f]) continue;
    std::array<int, 3> t{};
    for (int i = 0; i < 3; ++i) {
      int& id = index[tri_[f][i]];
      if (id < 0) {
        id = int(out.positions.size());
        out.positions.push_back(position_[tri_[f][i]] + centre_);
        out.quadrics.push_back(quadric_[tri_[f][i]]);
      }
      t[i] = id;
    }
    out.triangles.push_back(t);
    if (!region_.empty()) out.regions.push_back(region_[f]);
  }
  return out;
}

}  // namespace

CollapseResult collapse_edges(const Mesh& mesh, const CollapseOptions& options) {
  Decimator d(mesh, options);
  return d.run();
}

}  // namespace hvsa::detail
