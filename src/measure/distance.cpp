// measure_distance: sample each surface, find the closest point of the other
// surface for every sample with a CGAL AABB tree, and reduce.
//
// Samples of a surface (only its faces of positive area count):
//   - every vertex of such a face and the midpoint of every such edge: they
//     catch what a few random points miss (the far corner of a thin sliver, the
//     tip of a spike) and make max exact where it is reached at a vertex, which
//     is always the case from a piecewise-linear surface to a convex region;
//     the midpoints only while the vertices are no more than `samples` (a
//     denser surface's vertices already outnumber the area samples);
//   - `samples` points spread over the faces by area, by systematic sampling:
//     face f gets floor or ceil of samples * area_f / total_area (one seeded
//     offset for the whole surface decides which), each point uniform in its
//     triangle from a generator seeded by (seed, surface, face). Same seed,
//     same points, whatever the thread count.
// max is over all samples; mean and rms are over the area samples only,
// weighted equally, so that they estimate the area-weighted mean of the
// distance whatever the tessellation (vertices crowd where faces are small).
// With `samples` = 0, mean and rms fall back to the vertices and midpoints.
//
// Precision: each surface lives in a frame centred on its bounding box (see
// FaceData), and the points of A are moved into B's frame by the difference of
// the two centres, which is exact or nearly so when they are close: meshes far
// from the coordinate origin lose no digits, and a vertex of B queried against
// B is found at distance ~1e-16 of the diagonal.
#include "hvsa/distance.h"

#include <tbb/blocked_range.h>
#include <tbb/parallel_for.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <memory>
#include <optional>
#include <utility>
#include <vector>

#include "hvsa/errors.h"
#include "measure/closest_point.h"
#include "measure/surface_samples.h"

namespace hvsa {
namespace {

using detail::ClosestPoint;
using detail::Samples;
using detail::Surface;
using detail::sample;

/// Distances from `samples` (in their frame, whose origin is `shift` from the
/// target's) to the target surface. Also returns Σd² of the samples that
/// count towards mean and rms, and how many they are.
struct Measured {
  OneSidedDistance result;
  double sum_squares = 0;
  std::size_t averaged = 0;
};

/// When two surfaces have the same triangles (a mesh and the mesh with its
/// vertices moved, as projected.ply is to the input), a sample's counterpart
/// on the other surface (the same vertex, or the same point of the same face)
/// is near its closest point there and starts the search. A counterpart
/// counts only on a face of positive area, the faces the tree holds, so the
/// distances are those of the unhinted search.
class Counterparts {
 public:
  /// Null unless `from` and `to` have the same triangles.
  static std::unique_ptr<Counterparts> of(const Surface& from, const Surface& to) {
    if (from.data.triangles != to.data.triangles) return nullptr;
    auto c = std::unique_ptr<Counterparts>(new Counterparts(to));
    for (int f : to.faces)
      for (int v : to.data.triangles[f]) c->on_tree_[v] = 1;
    return c;
  }
  /// Sample i's counterpart in `to`'s frame; false when it has none.
  bool hint(const Samples& s, std::size_t i, Eigen::Vector3d& out) const {
    if (i < s.first_area_sample) {
      for (int v : s.source[i])
        if (on_tree_[v]) {
          out = to_.data.positions[v];
          return true;
        }
      return false;
    }
    const std::size_t k = i - s.first_area_sample;
    const int f = s.face[k];
    if (!(to_.data.area[f] > 0)) return false;
    const Eigen::Vector3d &a = to_.corner(f, 0), &b = to_.corner(f, 1), &c = to_.corner(f, 2);
    out = a + s.uv[k][0] * (b - a) + s.uv[k][1] * (c - a);
    return true;
  }

 private:
  explicit Counterparts(const Surface& to) : to_(to), on_tree_(to.data.positions.size(), 0) {}
  const Surface& to_;
  std::vector<char> on_tree_;
};

Measured measure(const Samples& samples, const Eigen::Vector3d& shift, const ClosestPoint& target,
                 const Counterparts* counterparts, const std::function<void(double)>& progress) {
  std::vector<double> d(samples.points.size());
  // In 20 slices, for progress.
  constexpr std::size_t kSlices = 20;
  for (std::size_t slice = 0; slice < kSlices; ++slice) {
    const std::size_t begin = d.size() * slice / kSlices, end = d.size() * (slice + 1) / kSlices;
    tbb::parallel_for(tbb::blocked_range<std::size_t>(begin, end, 1024),
                      [&](const tbb::blocked_range<std::size_t>& r) {
                        Eigen::Vector3d hint;
                        for (std::size_t i = r.begin(); i != r.end(); ++i)
                          d[i] = counterparts && counterparts->hint(samples, i, hint)
                                     ? target.distance(samples.points[i] + shift, hint)
                                     : target.distance(samples.points[i] + shift);
                      });
    if (progress) progress(double(slice + 1) / kSlices);
  }
  Measured m;
  m.result.samples = d.size();
  for (double x : d) m.result.max = std::max(m.result.max, x);
  // Sequential sums: the same result for any thread count.
  const std::size_t first = samples.first_area_sample < d.size() ? samples.first_area_sample : 0;
  double sum = 0;
  for (std::size_t i = first; i < d.size(); ++i) {
    sum += d[i];
    m.sum_squares += d[i] * d[i];
  }
  m.averaged = d.size() - first;
  m.result.mean = sum / double(m.averaged);
  m.result.rms = std::sqrt(m.sum_squares / double(m.averaged));
  return m;
}

}  // namespace

std::vector<DistanceReport> measure_distances(const Mesh& a, std::span<const Mesh* const> others,
                                              const DistanceOptions& options) {
  validate(a, "first mesh");
  for (const Mesh* b : others) validate(*b, "second mesh");
  // Progress: each tree about a tenth of the work of one pair, each
  // direction of measurement two fifths.
  const double pairs = double(std::max<std::size_t>(others.size(), 1));
  auto report = [&](double from, double to) {
    return [&options, from, to, pairs](double part) {
      if (options.progress) options.progress((from + (to - from) * part) / pairs);
    };
  };
  // The first mesh's samples and tree serve every pair. The trees are
  // built side by side (CGAL builds one on one thread).
  std::optional<Surface> sa;
  std::vector<std::optional<Surface>> sb(others.size());
  std::unique_ptr<ClosestPoint> ta;
  std::vector<std::unique_ptr<ClosestPoint>> tb(others.size());
  tbb::parallel_for(std::size_t(0), others.size() + 1, [&](std::size_t i) {
    if (i == 0) {
      sa.emplace(a);
      ta = std::make_unique<ClosestPoint>(*sa);
    } else {
      sb[i - 1].emplace(*others[i - 1]);
      tb[i - 1] = std::make_unique<ClosestPoint>(*sb[i - 1]);
    }
  });
  report(0.0, 0.2)(1.0);
  const Samples samples_a = sample(*sa, options.samples, options.seed, 1);
  const double diagonal = bounding_box_diagonal(a);
  std::vector<DistanceReport> reports;
  for (std::size_t i = 0; i < others.size(); ++i) {
    const double at = double(i);
    const Eigen::Vector3d a_in_b = sa->data.origin - sb[i]->data.origin;
    const Measured ab = measure(samples_a, a_in_b, *tb[i], Counterparts::of(*sa, *sb[i]).get(),
                                report(at + 0.2, at + 0.6));
    const Measured ba = measure(sample(*sb[i], options.samples, options.seed, 2), -a_in_b, *ta,
                                Counterparts::of(*sb[i], *sa).get(), report(at + 0.6, at + 1.0));
    DistanceReport r;
    r.a_to_b = ab.result;
    r.b_to_a = ba.result;
    r.hausdorff = std::max(ab.result.max, ba.result.max);
    r.rms = std::sqrt((ab.sum_squares + ba.sum_squares) / double(ab.averaged + ba.averaged));
    r.diagonal = diagonal;
    reports.push_back(r);
  }
  return reports;
}

DistanceReport measure_distance(const Mesh& a, const Mesh& b, const DistanceOptions& options) {
  const Mesh* others[] = {&b};
  return measure_distances(a, others, options).front();
}

}  // namespace hvsa
