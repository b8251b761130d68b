// Fitting a coarse mesh to the input. See fit_to_input.h.
#include "approximation/fit_to_input.h"

#include <CGAL/AABB_traits.h>
#include <CGAL/AABB_tree.h>
#include <CGAL/AABB_triangle_primitive.h>
#include <CGAL/Simple_cartesian.h>
#include <tbb/blocked_range.h>
#include <tbb/parallel_for.h>

#include <Eigen/Sparse>
#include <Eigen/SparseCholesky>
#include <algorithm>
#include <cmath>
#include <memory>

namespace hvsa::detail {
namespace {

using Kernel = CGAL::Simple_cartesian<double>;
using Point = Kernel::Point_3;
using Triangle = Kernel::Triangle_3;
using Primitive = CGAL::AABB_triangle_primitive<Kernel, std::vector<Triangle>::const_iterator>;
using Tree = CGAL::AABB_tree<CGAL::AABB_traits<Kernel, Primitive>>;

/// A point of the input that the coarse mesh should pass through: an input
/// vertex, once per region among its triangles, weighted by a third of the
/// area of those triangles.
struct Samples {
  std::vector<Eigen::Vector3d> point;
  std::vector<int> region;
  std::vector<double> weight;
};

Samples input_samples(const Mesh& input, const std::vector<int>& regions, const Eigen::Vector3d& centre) {
  // Up to three regions per vertex; a fourth joins the last one.
  struct Slots {
    std::array<int, 3> region{-1, -1, -1};
    std::array<double, 3> weight{};
  };
  std::vector<Slots> slots(input.num_vertices());
  for (std::size_t f = 0; f < input.num_faces(); ++f) {
    const auto& t = input.triangles[f];
    if (t[0] == t[1] || t[1] == t[2] || t[0] == t[2]) continue;
    const Eigen::Vector3d& p0 = input.positions[t[0]];
    const double area =
        0.5 * (input.positions[t[1]] - p0).cross(input.positions[t[2]] - p0).norm();
    if (!(area > 0)) continue;
    const int r = regions.empty() ? 0 : regions[f];
    for (int v : t) {
      Slots& s = slots[v];
      int i = 0;
      while (i < 3 && s.region[i] != -1 && s.region[i] != r) ++i;
      if (i == 3) i = 2;
      if (s.region[i] == -1) s.region[i] = r;
      s.weight[i] += area / 3;
    }
  }
  Samples out;
  for (std::size_t v = 0; v < slots.size(); ++v)
    for (int i = 0; i < 3; ++i)
      if (slots[v].region[i] != -1 && slots[v].weight[i] > 0) {
        out.point.push_back(input.positions[v] - centre);
        out.region.push_back(slots[v].region[i]);
        out.weight.push_back(slots[v].weight[i]);
      }
  return out;
}

Eigen::Vector3d to_eigen(const Point& p) { return {p.x(), p.y(), p.z()}; }
Point to_point(const Eigen::Vector3d& p) { return {p.x(), p.y(), p.z()}; }

/// Barycentric coordinates of q (a point of the triangle) in (a, b, c),
/// clamped to the triangle.
Eigen::Vector3d barycentric(const Eigen::Vector3d& a, const Eigen::Vector3d& b, const Eigen::Vector3d& c,
                            const Eigen::Vector3d& q) {
  const Eigen::Vector3d e0 = b - a, e1 = c - a, d = q - a;
  const double d00 = e0.dot(e0), d01 = e0.dot(e1), d11 = e1.dot(e1);
  const double d20 = d.dot(e0), d21 = d.dot(e1);
  const double den = d00 * d11 - d01 * d01;
  if (!(std::abs(den) > 0)) return {1.0 / 3, 1.0 / 3, 1.0 / 3};
  double v = (d11 * d20 - d01 * d21) / den;
  double w = (d00 * d21 - d01 * d20) / den;
  v = std::clamp(v, 0.0, 1.0);
  w = std::clamp(w, 0.0, 1.0);
  if (v + w > 1) {
    const double s = v + w;
    v /= s, w /= s;
  }
  return {1 - v - w, v, w};
}

/// Closest points on a set of triangles grouped by region: one AABB tree per
/// region, and one over all of them for a region that has none.
class RegionTrees {
 public:
  /// Triangle t has corners positions[triangles[t][*]] and region regions[t]
  /// (all 0 when regions is empty).
  RegionTrees(const std::vector<Eigen::Vector3d>& positions, const std::vector<std::array<int, 3>>& triangles,
              const std::vector<int>& regions, int region_count, const Eigen::Vector3d& offset) {
    triangles_.resize(region_count + 1);
    ids_.resize(region_count + 1);
    for (std::size_t t = 0; t < triangles.size(); ++t) {
      const auto& tri = triangles[t];
      const Triangle tr(to_point(positions[tri[0]] - offset), to_point(positions[tri[1]] - offset),
                        to_point(positions[tri[2]] - offset));
      if (tr.is_degenerate()) continue;
      const int r = regions.empty() ? 0 : regions[t];
      if (r >= 0 && r < region_count) {
        triangles_[r].push_back(tr);
        ids_[r].push_back(int(t));
      }
      if (region_count > 1) {
        triangles_[region_count].push_back(tr);
        ids_[region_count].push_back(int(t));
      }
    }
    trees_.resize(region_count + 1);
    for (int r = 0; r <= region_count; ++r) {
      if (triangles_[r].empty()) continue;
      trees_[r] = std::make_unique<Tree>(triangles_[r].begin(), triangles_[r].end());
      trees_[r]->accelerate_distance_queries();
    }
    all_ = region_count > 1 ? region_count : 0;
    if (region_count == 1) {
      local_of_.assign(triangles.size(), -1);
      for (std::size_t i = 0; i < ids_[0].size(); ++i) local_of_[ids_[0][i]] = int(i);
    }
  }

  /// The closest point and its triangle (-1 when there is none).
  std::pair<Eigen::Vector3d, int> closest(const Eigen::Vector3d& p, int region) const {
    const int r = region >= 0 && region < int(trees_.size()) && trees_[region] ? region : all_;
    if (!trees_[r]) return {p, -1};
    const auto hit = trees_[r]->closest_point_and_primitive(to_point(p));
    const int local = int(hit.second - triangles_[r].begin());
    return {to_eigen(hit.first), ids_[r][local]};
  }

  /// The same, starting from a known point `near` of triangle `near_triangle`
  /// (the last answer): a much shorter search when the answer has barely
  /// moved. Only with one region.
  std::pair<Eigen::Vector3d, int> closest(const Eigen::Vector3d& p, int region, const Eigen::Vector3d& near,
                                          int near_triangle) const {
    if (local_of_.empty() || near_triangle < 0 || local_of_[near_triangle] < 0 || !trees_[0])
      return closest(p, region);
    const auto start = std::make_pair(to_point(near), triangles_[0].cbegin() + local_of_[near_triangle]);
    const auto hit = trees_[0]->closest_point_and_primitive(to_point(p), start);
    const int local = int(hit.second - triangles_[0].begin());
    return {to_eigen(hit.first), ids_[0][local]};
  }

 private:
  std::vector<std::vector<Triangle>> triangles_;
  std::vector<std::vector<int>> ids_;
  std::vector<std::unique_ptr<Tree>> trees_;
  std::vector<int> local_of_;  // triangle -> index in the tree, with one region
  int all_ = 0;
};

/// One term of the fit: the point with barycentric coordinates `bary` on
/// coarse triangle `triangle` should be at `target`.
struct Correspondence {
  int triangle = -1;
  int input_triangle = -1;  // for a coarse point: the input triangle of target
  Eigen::Vector3d bary = Eigen::Vector3d::Zero();
  Eigen::Vector3d target = Eigen::Vector3d::Zero();
  double weight = 0;
};

/// Points of each coarse triangle matched against the input: the corners,
/// the edge midpoints and the centroid, a seventh of the area each.
constexpr int kCoarseSamples = 7;
const Eigen::Vector3d kCoarseBary[kCoarseSamples] = {
    {1, 0, 0}, {0, 1, 0}, {0, 0, 1}, {0.5, 0.5, 0}, {0, 0.5, 0.5}, {0.5, 0, 0.5}, {1.0 / 3, 1.0 / 3, 1.0 / 3}};

}  // namespace

int fit_to_input(CoarseMesh& coarse, const Mesh& input, const std::vector<int>& input_regions,
                 const std::vector<Quadric>& quadrics, const Eigen::Vector3d& centre,
                 const FitToInputOptions& options) {
  const std::size_t n = coarse.positions.size();
  const std::size_t nt = coarse.triangles.size();
  if (n == 0 || nt == 0 || options.rounds <= 0) return 0;
  static const std::vector<int> kOneRegion;
  const std::vector<int>& in_regions = options.by_region ? input_regions : kOneRegion;
  const std::vector<int>& coarse_regions = options.by_region ? coarse.regions : kOneRegion;
  const Samples samples = input_samples(input, in_regions, centre);
  if (samples.point.empty()) return 0;
  int regions = 1;
  for (int r : samples.region) regions = std::max(regions, r + 1);
  for (int r : coarse_regions) regions = std::max(regions, r + 1);
  // The input's triangles, for the other direction (coarse points to input).
  const RegionTrees input_trees(input.positions, input.triangles, in_regions, regions, centre);

  std::vector<Eigen::Vector3d> x(n);
  for (std::size_t v = 0; v < n; ++v) x[v] = coarse.positions[v] - centre;
  const double mu = options.prior_weight;
  const double power = options.power;

  // Both directions of the distance, as correspondences at positions `pos`.
  const std::size_t ni = samples.point.size();
  std::vector<Correspondence> terms(ni + kCoarseSamples * nt);
  // `area_pos`: the positions the coarse points' weights (their triangle's
  // area) come from, the round's start, so that trials are weighed alike.
  auto correspond = [&](const std::vector<Eigen::Vector3d>& pos, const std::vector<Eigen::Vector3d>& area_pos) {
    const RegionTrees coarse_trees(pos, coarse.triangles, coarse_regions, regions, Eigen::Vector3d::Zero());
    tbb::parallel_for(tbb::blocked_range<std::size_t>(0, terms.size(), 512),
                      [&](const tbb::blocked_range<std::size_t>& range) {
                        for (std::size_t i = range.begin(); i != range.end(); ++i) {
                          Correspondence& c = terms[i];
                          if (i < ni) {
                            // Start from where this point's match was (moved with the mesh).
                            Eigen::Vector3d near = Eigen::Vector3d::Zero();
                            if (c.triangle >= 0) {
                              const auto& old = coarse.triangles[c.triangle];
                              near = c.bary(0) * pos[old[0]] + c.bary(1) * pos[old[1]] + c.bary(2) * pos[old[2]];
                            }
                            const auto [q, t] = coarse_trees.closest(samples.point[i], samples.region[i], near, c.triangle);
                            c.triangle = t;
                            c.target = samples.point[i];
                            c.weight = samples.weight[i];
                            if (t >= 0) {
                              const auto& tri = coarse.triangles[t];
                              c.bary = barycentric(pos[tri[0]], pos[tri[1]], pos[tri[2]], q);
                            }
                          } else {
                            const std::size_t t = (i - ni) / kCoarseSamples;
                            const auto& tri = coarse.triangles[t];
                            c.triangle = int(t);
                            c.bary = kCoarseBary[(i - ni) % kCoarseSamples];
                            const Eigen::Vector3d p =
                                c.bary(0) * pos[tri[0]] + c.bary(1) * pos[tri[1]] + c.bary(2) * pos[tri[2]];
                            const double area = 0.5 * (area_pos[tri[1]] - area_pos[tri[0]])
                                                          .cross(area_pos[tri[2]] - area_pos[tri[0]])
                                                          .norm();
                            const int region = coarse_regions.empty() ? 0 : coarse_regions[t];
                            const auto [q, hit] = input_trees.closest(p, region, c.target, c.input_triangle);
                            c.target = q;
                            c.input_triangle = hit;
                            c.weight = hit >= 0 ? area / kCoarseSamples : 0.0;
                          }
                        }
                      });
  };
  auto residual2 = [&](const std::vector<Eigen::Vector3d>& pos, const Correspondence& c) {
    const auto& tri = coarse.triangles[c.triangle];
    const Eigen::Vector3d p = c.bary(0) * pos[tri[0]] + c.bary(1) * pos[tri[1]] + c.bary(2) * pos[tri[2]];
    return (p - c.target).squaredNorm();
  };
  // Residuals in units of `scale2` (the mean squared residual at the start),
  // clamped, so that |r|^power neither overflows nor vanishes.
  double scale2 = 1;
  auto relative = [&](double r2) { return std::min(r2 / scale2, 1e6); };
  auto energy = [&](const std::vector<Eigen::Vector3d>& pos) {
    double e = 0;
    for (const Correspondence& c : terms)
      if (c.triangle >= 0 && c.weight > 0) e += c.weight * std::pow(relative(residual2(pos, c)), 0.5 * power);
    for (std::size_t v = 0; v < n; ++v) e += mu * quadrics[v](pos[v]) / scale2;
    return e;
  };
  // The largest residual: a step may not raise it (the Hausdorff distance
  // is what the fit must not spoil).
  auto largest = [&](const std::vector<Eigen::Vector3d>& pos) {
    double m = 0;
    for (const Correspondence& c : terms)
      if (c.triangle >= 0 && c.weight > 0) m = std::max(m, residual2(pos, c));
    return m;
  };
  auto normal = [&](const std::vector<Eigen::Vector3d>& pos, const std::array<int, 3>& t) {
    return Eigen::Vector3d((pos[t[1]] - pos[t[0]]).cross(pos[t[2]] - pos[t[0]]));
  };

  int kept = 0;
  correspond(x, x);
  {
    double sum = 0, total = 0;
    for (const Correspondence& c : terms)
      if (c.triangle >= 0 && c.weight > 0) sum += c.weight * residual2(x, c), total += c.weight;
    if (!(total > 0) || !(sum > 0)) return 0;  // nothing to match, or exact already
    scale2 = sum / total;
  }
  double current = energy(x), worst = largest(x);
  const std::vector<Eigen::Vector3d> start = x;  // the fold test compares with the decimated mesh
  for (int round = 0; round < options.rounds; ++round) {
    // Iteratively reweighted least squares towards the L^power norm:
    // weights |r|^(power - 2), relative to the RMS residual.
    std::vector<Eigen::Matrix3d> bb(nt, Eigen::Matrix3d::Zero());  // Σ w b bᵀ
    std::vector<Eigen::Matrix3d> bp(nt, Eigen::Matrix3d::Zero());  // Σ w b targetᵀ
    for (const Correspondence& c : terms) {
      if (c.triangle < 0 || !(c.weight > 0)) continue;
      double w = c.weight;
      if (power != 2) w *= std::pow(relative(residual2(x, c)) + 1e-6, 0.5 * (power - 2));
      bb[c.triangle] += w * c.bary * c.bary.transpose();
      bp[c.triangle] += w * c.bary * c.target.transpose();
    }
    std::vector<Eigen::Triplet<double>> triplets;
    triplets.reserve(27 * nt + 9 * n);
    Eigen::VectorXd rhs = Eigen::VectorXd::Zero(3 * Eigen::Index(n));
    std::vector<double> diagonal(n, 0.0);
    for (std::size_t t = 0; t < nt; ++t) {
      const auto& tri = coarse.triangles[t];
      for (int a = 0; a < 3; ++a) {
        for (int b = 0; b < 3; ++b)
          for (int d = 0; d < 3; ++d) triplets.emplace_back(3 * tri[a] + d, 3 * tri[b] + d, bb[t](a, b));
        for (int d = 0; d < 3; ++d) rhs(3 * tri[a] + d) += bp[t](a, d);
        diagonal[tri[a]] += bb[t](a, a);
      }
    }
    for (std::size_t v = 0; v < n; ++v) {
      const Eigen::Matrix3d A = mu * quadrics[v].A();
      const Eigen::Vector3d b = mu * quadrics[v].b();
      // A small pull towards the current place keeps a vertex without
      // samples or planes where it is, and the system definite.
      const double eps = 1e-6 * (diagonal[v] + A.trace()) + 1e-300;
      for (int r = 0; r < 3; ++r) {
        for (int c = 0; c < 3; ++c) triplets.emplace_back(3 * v + r, 3 * v + c, A(r, c) + (r == c ? eps : 0.0));
        rhs(3 * v + r) += -b(r) + eps * x[v](r);
      }
    }
    Eigen::SparseMatrix<double> M(3 * Eigen::Index(n), 3 * Eigen::Index(n));
    M.setFromTriplets(triplets.begin(), triplets.end());
    Eigen::SimplicialLDLT<Eigen::SparseMatrix<double>> solver(M);
    if (solver.info() != Eigen::Success) break;
    const Eigen::VectorXd solution = solver.solve(rhs);
    if (solver.info() != Eigen::Success || !solution.allFinite()) break;

    std::vector<Eigen::Vector3d> y(n);
    for (std::size_t v = 0; v < n; ++v) y[v] = solution.segment<3>(3 * Eigen::Index(v));
    // No triangle may fold or collapse: vertices of one that would stay put.
    auto keep_unfolded = [&](std::vector<Eigen::Vector3d>& trial) {
      for (int pass = 0; pass < 100; ++pass) {
        bool changed = false;
        for (const auto& tri : coarse.triangles) {
          const Eigen::Vector3d before = normal(start, tri), after = normal(trial, tri);
          double longest2 = 0;
          for (int i = 0; i < 3; ++i)
            longest2 = std::max(longest2, (trial[tri[(i + 1) % 3]] - trial[tri[i]]).squaredNorm());
          const double an = after.norm(), bn = before.norm();
          const bool bad = !(an > 1e-8 * longest2) || (bn > 0 && before.dot(after) < 0.5 * bn * an);
          if (!bad) continue;
          for (int v : tri)
            if (trial[v] != x[v]) trial[v] = x[v], changed = true;
        }
        if (!changed) return;
      }
      trial = x;  // did not settle: no move this round
    };
    keep_unfolded(y);
    // A reweighted step need not lower the energy in full: halve it until it
    // does (the correspondences are found again at each trial).
    correspond(y, x);
    double next = energy(y), next_worst = largest(y);
    for (int half = 0; half < 4 && !(next < current && next_worst <= worst); ++half) {
      for (std::size_t v = 0; v < n; ++v) y[v] = 0.5 * (x[v] + y[v]);
      keep_unfolded(y);
      correspond(y, x);
      next = energy(y);
      next_worst = largest(y);
    }
    if (!(next < current && next_worst <= worst)) {
      correspond(x, x);
      break;
    }
    // The next round weighs its trials from here.
    correspond(y, y);
    next = energy(y);
    next_worst = largest(y);
    current = next;
    worst = next_worst;
    x.swap(y);
    ++kept;
    if (options.progress) options.progress(double(round + 1) / options.rounds);
  }
  for (std::size_t v = 0; v < n; ++v) coarse.positions[v] = x[v] + centre;
  return kept;
}

}  // namespace hvsa::detail
