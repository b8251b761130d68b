// Greedy quadric edge collapse on flat arrays: the loop. See decimator.h.
#include "approximation/edge_collapse.h"

#include <algorithm>
#include <cmath>
#include <string>
#include <tbb/blocked_range.h>
#include <tbb/parallel_for.h>
#include <tbb/parallel_sort.h>

#include "approximation/decimator.h"
#include "hvsa/errors.h"

namespace hvsa::detail {
namespace collapse {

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
  // Keyed by the estimate, not planned: most entries go stale (an end
  // changes) before they come up, and one that comes up is planned then and
  // waits again when its cost is higher (run()), so the order stays nearly
  // that of the planned costs at a fraction of the neighbourhood scans.
  if (a > b) std::swap(a, b);
  if (locked(a) || locked(b)) return;
  const double cost = estimate(a, b);
  if (!std::isfinite(cost)) return;
  heap_.push({key(cost), stamp_of(a, b), a, b});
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

bool Decimator::try_collapse(const HeapEntry& e) {
  if (!vertex_alive_[e.a] || !vertex_alive_[e.b] || stamp_of(e.a, e.b) != e.stamp) return false;
  // The ends are as they were, but their neighbourhoods may not be (a
  // region boundary vertex whose last other-region triangle went): plan
  // again, and wait in the heap if that made the collapse dearer.
  const Plan planned = plan(e.a, e.b);
  if (!planned.allowed) return false;
  if (key(planned.cost) > e.cost) {
    heap_.push({key(planned.cost), e.stamp, e.a, e.b});
    return false;
  }
  Plan chosen = planned;
  if (!legal(chosen)) {
    // The optimum folds the fan: the best of the ends and the midpoint
    // that does not (a flat fan's optimum may lie anywhere on its plane,
    // but its vertices are on it too), at its own cost.
    if (!fallback(chosen)) {
      blocked_[e.a] = blocked_[e.b] = 1;
      return false;
    }
    if (key(chosen.cost) > e.cost) {
      heap_.push({key(chosen.cost), e.stamp, e.a, e.b});
      return false;
    }
  }
  const Plan& p = chosen;
  apply(p);
  last_kept_ = p.kept;
  ++collapses_;
  push_edges_of(p.kept);
  // Edges refused earlier near the collapse may be allowed now.
  for (int w : neighbours_after_)
    if (blocked_[w]) {
      blocked_[w] = 0;
      push_edges_of(w);
    }
  // Geometric growth between compactions keeps them O(1) per collapse.
  if (refs_.size() > 2 * refs_compacted_ + (1u << 16)) compact_refs();
  if (options_.progress && alive_faces_ + report_step_ <= next_report_) {
    next_report_ = alive_faces_;
    options_.progress(alive_faces_);
  }
  return true;
}

void Decimator::start_reports() {
  const std::size_t target = options_.target_faces;
  next_report_ = alive_faces_;
  report_step_ = std::max<std::size_t>(1, (alive_faces_ - std::min(alive_faces_, target)) / 100);
}

bool Decimator::collapse_below(float cap) {
  if (!reports_started_) start_reports(), reports_started_ = true;
  const std::size_t target = options_.target_faces;
  while (alive_faces_ > target) {
    // A pass: every edge once, then collapses until the heap runs dry.
    if (!pass_open_) {
      push_all_edges();
      pass_open_ = true;
      pass_collapses_ = collapses_;
    }
    while (!heap_.empty() && alive_faces_ > target) {
      if (heap_.top().cost > cap) return true;  // the rest waits for a higher cap
      try_collapse(heap_.pop());
    }
    if (alive_faces_ <= target) break;
    pass_open_ = false;
    if (collapses_ == pass_collapses_) return false;  // none is left
  }
  return false;
}

CollapseResult Decimator::run() {
  CollapseResult out;
  if (structure_)
    for (std::size_t v = 0; v < position_.size(); ++v)
      if (vertex_alive_[v] && status_of(labels_of(int(v))) == kAnchor) ++out.anchors;

  const std::size_t target = options_.target_faces;
  const float no_cap = std::numeric_limits<float>::infinity();
  collapse_below(no_cap);
  // No collapse is left that keeps the structure: a target the user set is
  // theirs, so the rules give way (and the result says so when that made a
  // difference). Without a target the rules decide where to stop.
  if (alive_faces_ > target && structure_ && target > 0 && options_.relax_for_target) {
    structure_ = false;
    const std::size_t before = collapses_;
    collapse_below(no_cap);
    relaxed_ = collapses_ > before;
  }
  if (options_.progress) options_.progress(alive_faces_);
  CollapseResult r = extract();
  r.collapses = collapses_;
  r.anchors = out.anchors;
  r.target_reached = alive_faces_ <= target;
  r.structure_relaxed = relaxed_;
  return r;
}

CollapseResult Decimator::result() const {
  CollapseResult r = extract();
  r.collapses = collapses_;
  r.target_reached = alive_faces_ <= options_.target_faces;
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
        out.source_vertex.push_back(tri_[f][i]);
      }
      t[i] = id;
    }
    out.triangles.push_back(t);
    if (!region_.empty()) out.regions.push_back(region_[f]);
  }
  return out;
}

}  // namespace collapse

CollapseResult collapse_edges(const Mesh& mesh, const CollapseOptions& options) {
  collapse::Decimator d(mesh, options);
  return d.run();
}

void check_collapse_size(const Mesh& mesh, const char* what) {
  validate(mesh, what);
  if (mesh.num_faces() > 500'000'000 || mesh.num_vertices() > 500'000'000)
    throw InputError(std::string(what) + ": more than 500 million triangles or vertices");
}

std::function<void(std::size_t)> collapse_progress(std::size_t start, std::size_t target,
                                                   std::function<void(double)> report) {
  const std::size_t goal = std::min(target, start);
  return [=](std::size_t faces) {
    const double span = double(start - goal);
    report(span > 0 ? std::clamp(double(start - faces) / span, 0.0, 1.0) : 1.0);
  };
}

}  // namespace hvsa::detail
