// The decimator behind collapse_edges (edge_collapse.h): its state and steps.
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
// Its parts: decimator_build.cpp (set-up, quadrics), collapse_rules.cpp
// (the plan and legality of one collapse), edge_collapse.cpp (the loop).
#pragma once
#include <algorithm>
#include <array>
#include <cstdint>
#include <limits>
#include <vector>

#include <tbb/enumerable_thread_specific.h>

#include "approximation/edge_collapse.h"
#include "approximation/quadric.h"
#include "detail/quaternary_heap.h"

namespace hvsa::detail::collapse {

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

inline Status status_of(const Labels& l) {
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

/// What a decimator starts from, in its frame (centred on `centre`, where
/// the quadrics keep their digits).
struct DecimatorInput {
  std::vector<Eigen::Vector3d> positions;
  /// No repeated vertex, no two with the same three vertices.
  std::vector<std::array<int, 3>> triangles;
  std::vector<int> regions;       ///< per triangle; empty without structure
  std::vector<int> source_face;   ///< per triangle: its index in the mesh
  std::vector<Quadric> quadrics;  ///< per vertex: its face and constraint planes
  /// Per vertex (empty: none): on a border or non-manifold edge.
  std::vector<std::uint8_t> feature;
  /// Per vertex (empty: none): no edge of it collapses, so it stays as it is.
  std::vector<std::uint8_t> locked;
  Eigen::Vector3d centre = Eigen::Vector3d::Zero();
  double diag2 = 0;  ///< squared bounding-box diagonal
  double inverse_cost_scale = 1;
};

/// The mesh in the decimator's frame with its quadrics: face planes, and
/// constraint planes through border, non-manifold and region-boundary edges.
DecimatorInput prepare(const Mesh& mesh, const CollapseOptions& options);

class Decimator {
 public:
  Decimator(const Mesh& mesh, const CollapseOptions& options) : Decimator(prepare(mesh, options), options) {}
  Decimator(DecimatorInput input, const CollapseOptions& options) : options_(options) {
    structure_ = !input.regions.empty();
    adopt(std::move(input));
  }

  /// Collapses in order of cost down to the target, then extracts the mesh.
  CollapseResult run();
  /// The same, resumable, for as long as the cheapest collapse left costs at
  /// most `cap` (a heap key: cost relative to the mesh's scale), with the
  /// structure rules never relaxed. True when it stopped at the cap; false
  /// at the target or with no collapse left.
  bool collapse_below(float cap);
  /// The mesh as it is (after collapse_below).
  CollapseResult result() const;
  /// Key of the cheapest waiting collapse (infinity when none waits).
  float cheapest() const { return heap_.empty() ? std::numeric_limits<float>::infinity() : heap_.top().cost; }
  std::size_t faces() const { return alive_faces_; }

 private:
  // ---- set-up -------------------------------------------------------------
  void adopt(DecimatorInput input);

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
  /// About the least cost plan(a, b) can give, from the two quadrics alone
  /// (no neighbourhood scan): the key of an edge pushed after a collapse.
  double estimate(int a, int b) const;
  void push_all_edges();
  /// Collapses the entry's edge if it is still current, allowed, not dearer
  /// than its key and legal (or legal elsewhere); true when it did.
  bool try_collapse(const HeapEntry& e);
  void start_reports();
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
  std::vector<std::uint8_t> locked_;  // empty: no vertex is locked
  bool locked(int v) const { return !locked_.empty() && locked_[v]; }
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
  std::size_t collapses_ = 0;
  std::size_t next_report_ = 0, report_step_ = 1;
  bool reports_started_ = false;
  bool pass_open_ = false;  // collapse_below: a pass's entries are in the heap
  std::size_t pass_collapses_ = 0;  // collapses_ when that pass began
};

}  // namespace hvsa::detail::collapse
