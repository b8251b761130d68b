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
#include "detail/splitmix.h"
#include "hvsa/distance.h"

#include <CGAL/AABB_traits.h>
#include <CGAL/AABB_tree.h>
#include <CGAL/AABB_triangle_primitive.h>
#include <CGAL/Simple_cartesian.h>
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
#include "mesh/face_data.h"

namespace hvsa {
namespace {

using Kernel = CGAL::Simple_cartesian<double>;
using Triangle = Kernel::Triangle_3;
using Primitive = CGAL::AABB_triangle_primitive<Kernel, std::vector<Triangle>::const_iterator>;
using Tree = CGAL::AABB_tree<CGAL::AABB_traits<Kernel, Primitive>>;

using detail::SplitMix;

std::uint64_t mix(std::uint64_t a, std::uint64_t b) { return SplitMix(a ^ SplitMix(b).next()).next(); }

/// The points measured on one surface, in its own local frame.
struct Samples {
  std::vector<Eigen::Vector3d> points;
  std::size_t first_area_sample = 0;  ///< points before it are vertices and edge midpoints
};

/// One surface: its face data (local frame) and its faces of positive area.
struct Surface {
  FaceData data;
  std::vector<int> faces;  ///< indices of the faces of positive area

  explicit Surface(const Mesh& mesh) : data(compute_face_data(mesh)) {
    for (std::size_t f = 0; f < data.size(); ++f)
      if (data.area[f] > 0) faces.push_back(static_cast<int>(f));
    if (faces.empty()) throw InputError("mesh has no face of positive area");
  }
  const Eigen::Vector3d& corner(int f, int k) const { return data.positions[data.triangles[f][k]]; }
};

Samples sample(const Surface& s, std::size_t count, std::uint64_t seed, std::uint64_t which) {
  Samples out;
  std::vector<char> used(s.data.positions.size(), 0);
  std::vector<std::pair<int, int>> edges;
  edges.reserve(3 * s.faces.size());
  for (int f : s.faces) {
    const auto& t = s.data.triangles[f];
    for (int k = 0; k < 3; ++k) {
      used[t[k]] = 1;
      edges.emplace_back(std::min(t[k], t[(k + 1) % 3]), std::max(t[k], t[(k + 1) % 3]));
    }
  }
  std::sort(edges.begin(), edges.end());
  edges.erase(std::unique(edges.begin(), edges.end()), edges.end());
  out.points.reserve(s.data.positions.size() + edges.size() + count);
  for (std::size_t v = 0; v < used.size(); ++v)
    if (used[v]) out.points.push_back(s.data.positions[v]);
  // A surface with more vertices than area samples is dense enough that its
  // edge midpoints add nothing the vertices miss (and they would be three
  // fifths of the queries of a mesh of a million triangles).
  if (count == 0 || out.points.size() <= count)
    for (const auto& [u, v] : edges)
      out.points.push_back(0.5 * (s.data.positions[u] + s.data.positions[v]));
  out.first_area_sample = out.points.size();
  if (count == 0) return out;

  double total = 0;
  for (int f : s.faces) total += s.data.area[f];
  const double per_area = double(count) / total;
  const std::uint64_t surface_seed = mix(seed, which);
  const double offset = SplitMix(surface_seed).uniform();
  double before = 0;  // area of the faces already visited
  std::size_t placed = 0;
  for (std::size_t i = 0; i < s.faces.size(); ++i) {
    const int f = s.faces[i];
    before += s.data.area[f];
    // The last face takes what rounding left, so that exactly `count` are placed.
    const std::size_t upto = i + 1 == s.faces.size()
                                 ? count
                                 : std::min(count, std::size_t(std::floor(before * per_area + offset)));
    if (upto <= placed) continue;
    SplitMix rng(mix(surface_seed, std::uint64_t(f) + 1));
    const Eigen::Vector3d &a = s.corner(f, 0), &b = s.corner(f, 1), &c = s.corner(f, 2);
    for (; placed < upto; ++placed) {
      // Uniform in the triangle: fold the unit square onto it.
      double u = rng.uniform(), v = rng.uniform();
      if (u + v > 1) {
        u = 1 - u;
        v = 1 - v;
      }
      out.points.push_back(a + u * (b - a) + v * (c - a));
    }
  }
  return out;
}

/// Closest-point queries on a surface, in its local frame.
class ClosestPoint {
 public:
  explicit ClosestPoint(const Surface& s) {
    triangles_.reserve(s.faces.size());
    auto point = [](const Eigen::Vector3d& p) { return Kernel::Point_3(p.x(), p.y(), p.z()); };
    for (int f : s.faces)
      triangles_.emplace_back(point(s.corner(f, 0)), point(s.corner(f, 1)), point(s.corner(f, 2)));
    tree_.insert(triangles_.cbegin(), triangles_.cend());
    // Both built now: queries from several threads then only read the tree.
    tree_.build();
    tree_.accelerate_distance_queries();
  }
  double distance(const Eigen::Vector3d& p) const {
    return std::sqrt(tree_.squared_distance(Kernel::Point_3(p.x(), p.y(), p.z())));
  }

 private:
  std::vector<Triangle> triangles_;
  Tree tree_;
};

/// Distances from `samples` (in their frame, whose origin is `shift` from the
/// target's) to the target surface. Also returns Σd² of the samples that
/// count towards mean and rms, and how many they are.
struct Measured {
  OneSidedDistance result;
  double sum_squares = 0;
  std::size_t averaged = 0;
};

Measured measure(const Samples& samples, const Eigen::Vector3d& shift, const ClosestPoint& target,
                 const std::function<void(double)>& progress) {
  std::vector<double> d(samples.points.size());
  // Each query starts from the tree's own hint (its nearest reference point).
  // The previous answer as hint was tried: 4x slower, as consecutive samples
  // (vertex order, face order) are often far apart. In 20 slices, for progress.
  constexpr std::size_t kSlices = 20;
  for (std::size_t slice = 0; slice < kSlices; ++slice) {
    const std::size_t begin = d.size() * slice / kSlices, end = d.size() * (slice + 1) / kSlices;
    tbb::parallel_for(tbb::blocked_range<std::size_t>(begin, end, 1024),
                      [&](const tbb::blocked_range<std::size_t>& r) {
                        for (std::size_t i = r.begin(); i != r.end(); ++i)
                          d[i] = target.distance(samples.points[i] + shift);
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
    const Measured ab = measure(samples_a, a_in_b, *tb[i], report(at + 0.2, at + 0.6));
    const Measured ba =
        measure(sample(*sb[i], options.samples, options.seed, 2), -a_in_b, *ta, report(at + 0.6, at + 1.0));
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
