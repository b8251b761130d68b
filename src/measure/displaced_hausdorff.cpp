#include "measure/displaced_hausdorff.h"

#include <tbb/blocked_range.h>
#include <tbb/parallel_for.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <numeric>
#include <stdexcept>
#include <utility>
#include <vector>

#include "measure/closest_point.h"
#include "measure/surface_samples.h"

namespace hvsa::detail {

// Whether each vertex, and each edge (u < v, sorted), lies on the surface:
// belongs to a face of positive area.
struct OnSurface {
  std::vector<char> vertex;
  std::vector<std::array<int, 2>> edges;

  OnSurface(const Surface& s, std::size_t vertices) : vertex(vertices, 0) {
    for (int f : s.faces) {
      const auto& t = s.data.triangles[f];
      for (int k = 0; k < 3; ++k) {
        vertex[t[k]] = 1;
        edges.push_back({std::min(t[k], t[(k + 1) % 3]), std::max(t[k], t[(k + 1) % 3])});
      }
    }
    std::sort(edges.begin(), edges.end());
    edges.erase(std::unique(edges.begin(), edges.end()), edges.end());
  }
  bool holds(const std::array<int, 2>& source) const {
    if (source[0] == source[1]) return vertex[source[0]] != 0;
    return std::binary_search(edges.begin(), edges.end(), source);
  }
};

namespace {

// max over the samples of their distance to `target` (samples in their own
// frame, `shift` from the target's), querying only those whose bound could
// beat the largest distance found. `floor` starts the search (the other
// direction's result); the result is the larger of the two.
double bounded_max(const Samples& samples, const std::vector<double>& bound, const Eigen::Vector3d& shift,
                   const ClosestPoint& target, double floor, double margin, std::size_t& queries) {
  std::vector<int> order(samples.points.size());
  std::iota(order.begin(), order.end(), 0);
  std::sort(order.begin(), order.end(), [&](int a, int b) { return bound[a] > bound[b] || (bound[a] == bound[b] && a < b); });
  double best = floor;
  std::vector<double> d;
  // In chunks (queried in parallel), each cut where the bounds fall below
  // the best distance so far.
  constexpr std::size_t kChunk = 512;
  for (std::size_t begin = 0; begin < order.size();) {
    std::size_t end = begin;
    while (end < order.size() && end - begin < kChunk && !(bound[order[end]] + margin < best)) ++end;
    if (end == begin) break;
    d.assign(end - begin, 0.0);
    tbb::parallel_for(tbb::blocked_range<std::size_t>(begin, end, 64), [&](const tbb::blocked_range<std::size_t>& r) {
      for (std::size_t i = r.begin(); i != r.end(); ++i) d[i - begin] = target.distance(samples.points[order[i]] + shift);
    });
    queries += end - begin;
    for (double x : d) best = std::max(best, x);
    begin = end;
  }
  return best;
}

}  // namespace

DisplacedHausdorff::DisplacedHausdorff(const Mesh& original)
    : original_(original),
      surface_(std::make_unique<Surface>(original)),
      samples_(std::make_unique<Samples>(sample(*surface_, 0, 0, 1))),
      on_original_(std::make_unique<OnSurface>(*surface_, original.positions.size())) {}

DisplacedHausdorff::~DisplacedHausdorff() = default;

double DisplacedHausdorff::operator()(const Mesh& moved) {
  if (moved.triangles != original_.triangles || moved.positions.size() != original_.positions.size())
    throw std::invalid_argument("DisplacedHausdorff: the moved mesh has other triangles than the original");
  queries_ = 0;
  const Surface other(moved);
  const Samples other_samples = sample(other, 0, 0, 2);
  const OnSurface on_moved(other, moved.positions.size());
  std::vector<double> moved_by(original_.positions.size());
  double scale = 0;
  for (std::size_t v = 0; v < moved_by.size(); ++v) {
    moved_by[v] = (moved.positions[v] - original_.positions[v]).norm();
    scale = std::max({scale, original_.positions[v].cwiseAbs().maxCoeff(), moved.positions[v].cwiseAbs().maxCoeff()});
  }
  // A sample's own point moved: its distance to the other surface is at most
  // that far when the moved point lies on that surface, else unbounded.
  auto bounds = [&](const Samples& s, const OnSurface& target_holds) {
    std::vector<double> b(s.points.size(), std::numeric_limits<double>::infinity());
    for (std::size_t i = 0; i < s.source.size(); ++i) {
      const auto& [u, v] = s.source[i];
      if (!target_holds.holds(s.source[i])) continue;
      b[i] = u == v ? moved_by[u]
                    : 0.5 * (moved.positions[u] + moved.positions[v] - original_.positions[u] - original_.positions[v]).norm();
    }
    return b;
  };
  // The bounds are exact lengths; the queries round in the surfaces' local
  // frames: a sample is skipped only when its bound is below the best by more
  // than that rounding.
  const double margin = 1e-12 * (1 + scale);
  const ClosestPoint moved_tree(other);
  const Eigen::Vector3d original_in_moved = surface_->data.origin - other.data.origin;
  const double forward = bounded_max(*samples_, bounds(*samples_, on_moved), original_in_moved, moved_tree, 0.0, margin, queries_);
  const std::vector<double> back_bound = bounds(other_samples, *on_original_);
  // The original's tree only when some sample of the moved copy could beat
  // the forward distance.
  const double top = *std::max_element(back_bound.begin(), back_bound.end());
  if (!(top + margin < forward)) {
    if (!tree_) tree_ = std::make_unique<ClosestPoint>(*surface_);
    return bounded_max(other_samples, back_bound, -original_in_moved, *tree_, forward, margin, queries_);
  }
  return forward;
}

}  // namespace hvsa::detail
