#include "support/ground_truth.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>

namespace hvsa::test {

// Shortest augmenting paths with row and column potentials, on the costs
// −weight.
std::vector<int> max_weight_matching(const std::vector<std::vector<double>>& weight) {
  const int n = static_cast<int>(weight.size());
  const double inf = std::numeric_limits<double>::infinity();
  // 1-based; column 0 is the virtual start of each augmenting path.
  std::vector<double> row_pot(n + 1, 0), col_pot(n + 1, 0);
  std::vector<int> row_of_col(n + 1, 0), prev_col(n + 1, 0);
  for (int row = 1; row <= n; ++row) {
    row_of_col[0] = row;
    int col = 0;
    std::vector<double> slack(n + 1, inf);
    std::vector<char> done(n + 1, 0);
    while (row_of_col[col] != 0) {
      done[col] = 1;
      const int r = row_of_col[col];
      double delta = inf;
      int next = -1;
      for (int c = 1; c <= n; ++c) {
        if (done[c]) continue;
        const double reduced = -weight[r - 1][c - 1] - row_pot[r] - col_pot[c];
        if (reduced < slack[c]) slack[c] = reduced, prev_col[c] = col;
        if (slack[c] < delta) delta = slack[c], next = c;
      }
      for (int c = 0; c <= n; ++c)
        if (done[c]) {
          row_pot[row_of_col[c]] += delta;
          col_pot[c] -= delta;
        } else {
          slack[c] -= delta;
        }
      col = next;
    }
    // Flip the path back to the start.
    while (col != 0) {
      const int p = prev_col[col];
      row_of_col[col] = row_of_col[p];
      col = p;
    }
  }
  std::vector<int> col_of_row(n, -1);
  for (int c = 1; c <= n; ++c)
    if (row_of_col[c] > 0) col_of_row[row_of_col[c] - 1] = c - 1;
  return col_of_row;
}

TruthScore score_against_truth(const std::vector<double>& face_area, const std::vector<int>& patch,
                               const std::vector<ProxyType>& patch_type, const std::vector<int>& region,
                               const std::vector<std::optional<ProxyType>>& region_type) {
  if (face_area.size() != patch.size() || region.size() != patch.size())
    throw std::invalid_argument("score_against_truth: per-face arrays of different sizes");
  const int np = static_cast<int>(patch_type.size()), nr = static_cast<int>(region_type.size());
  const int n = std::max(np, nr);
  std::vector<std::vector<double>> overlap(n, std::vector<double>(n, 0.0));
  std::vector<double> patch_area(np, 0.0);
  double total = 0, typed = 0;
  for (std::size_t f = 0; f < patch.size(); ++f) {
    const int p = patch[f], g = region[f];
    if (p < 0 || p >= np || g >= nr) throw std::invalid_argument("score_against_truth: label out of range");
    total += face_area[f];
    patch_area[p] += face_area[f];
    if (g < 0) continue;
    overlap[p][g] += face_area[f];
    if (region_type[g] == patch_type[p]) typed += face_area[f];
  }
  TruthScore s;
  s.patches = np;
  s.type_accuracy = total > 0 ? typed / total : 0.0;
  const std::vector<int> col = max_weight_matching(overlap);
  for (int p = 0; p < np; ++p) {
    const int g = col[p] < nr && overlap[p][col[p]] > 0 ? col[p] : -1;
    const double coverage = g >= 0 && patch_area[p] > 0 ? overlap[p][g] / patch_area[p] : 0.0;
    const bool ok = g >= 0 && coverage >= 0.9 && region_type[g] == patch_type[p];
    s.match.push_back(g);
    s.coverage.push_back(coverage);
    s.patch_recovered.push_back(ok);
    s.recovered += ok;
  }
  s.patch_recovery = np > 0 ? double(s.recovered) / np : 0.0;
  return s;
}

namespace {

// Angle between unit directions, up to sign where `either_sign`.
double angle_between(const Eigen::Vector3d& a, const Eigen::Vector3d& b, bool either_sign) {
  const double c = a.normalized().dot(b.normalized());
  const double s = a.normalized().cross(b.normalized()).norm();
  const double angle = std::atan2(s, c);
  return either_sign ? std::min(angle, M_PI - angle) : angle;
}

ParameterError radii(ParameterError e, double got, double truth) {
  e.length = std::max(e.length, std::abs(got - truth));
  e.radius = std::max(e.radius, std::abs(got - truth) / truth);
  return e;
}

}  // namespace

ParameterError parameter_error(const Proxy& fitted, const Proxy& truth) {
  ParameterError e;
  if (fitted.index() != truth.index()) {
    const double inf = std::numeric_limits<double>::infinity();
    return {inf, inf, inf};
  }
  if (const auto* plane = std::get_if<Plane>(&truth)) {
    const Plane* t = plane;
    const Plane& g = std::get<Plane>(fitted);
    e.length = std::abs(t->normal.normalized().dot(g.point - t->point));
    e.angle = angle_between(g.normal, t->normal, true);
  } else if (const auto* sphere = std::get_if<Sphere>(&truth)) {
    const Sphere* t = sphere;
    const Sphere& g = std::get<Sphere>(fitted);
    e.length = (g.center - t->center).norm();
    e = radii(e, g.radius, t->radius);
  } else if (const auto* cylinder = std::get_if<Cylinder>(&truth)) {
    const Cylinder* t = cylinder;
    const Cylinder& g = std::get<Cylinder>(fitted);
    const Eigen::Vector3d d = t->point - g.point, a = g.axis.normalized();
    e.length = (d - d.dot(a) * a).norm();
    e.angle = angle_between(g.axis, t->axis, true);
    e = radii(e, g.radius, t->radius);
  } else if (const auto* cone = std::get_if<Cone>(&truth)) {
    const Cone* t = cone;
    const Cone& g = std::get<Cone>(fitted);
    e.length = (g.apex - t->apex).norm();
    e.angle = std::max(angle_between(g.axis, t->axis, false), std::abs(g.half_angle - t->half_angle));
  } else if (const auto* torus = std::get_if<Torus>(&truth)) {
    const Torus* t = torus;
    const Torus& g = std::get<Torus>(fitted);
    e.length = (g.center - t->center).norm();
    e.angle = angle_between(g.axis, t->axis, true);
    e = radii(e, g.major_radius, t->major_radius);
    e = radii(e, g.minor_radius, t->minor_radius);
  }
  return e;
}

}  // namespace hvsa::test
