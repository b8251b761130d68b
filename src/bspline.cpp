#include "detail/bspline.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace hvsa::detail {

int quadratic_basis(int num_control, double t, double out[3]) {
  const int segments = num_control - 2;
  const double x = std::clamp(t, 0.0, 1.0) * segments;
  const int j = std::min(static_cast<int>(x), segments - 1);
  const double u = x - j;
  // Uniform interior weights, then the clamped end knots' corrections.
  double a = 0.5 * (1 - u) * (1 - u), b = 0.5 + u - u * u, c = 0.5 * u * u;
  if (segments == 1) {  // a single Bézier segment
    a = (1 - u) * (1 - u), b = 2 * u * (1 - u), c = u * u;
  } else if (j == 0) {
    a = (1 - u) * (1 - u), c = 0.5 * u * u;
    b = 1 - a - c;
  } else if (j == segments - 1) {
    a = 0.5 * (1 - u) * (1 - u), c = u * u;
    b = 1 - a - c;
  }
  out[0] = a, out[1] = b, out[2] = c;
  return j;
}

namespace {
// Bézier points of segment j.
void bezier(std::span<const Eigen::Vector3d> P, int j, Eigen::Vector3d& b0, Eigen::Vector3d& b1,
            Eigen::Vector3d& b2) {
  const int segments = static_cast<int>(P.size()) - 2;
  b0 = j == 0 ? P[0] : Eigen::Vector3d(0.5 * (P[j] + P[j + 1]));
  b1 = P[j + 1];
  b2 = j == segments - 1 ? P[j + 2] : Eigen::Vector3d(0.5 * (P[j + 1] + P[j + 2]));
}
}  // namespace

Eigen::Vector3d curve_point(std::span<const Eigen::Vector3d> control, double t) {
  double w[3];
  const int j = quadratic_basis(static_cast<int>(control.size()), t, w);
  return w[0] * control[j] + w[1] * control[j + 1] + w[2] * control[j + 2];
}

Eigen::Vector3d curve_derivative(std::span<const Eigen::Vector3d> control, double t) {
  const int segments = static_cast<int>(control.size()) - 2;
  const double x = std::clamp(t, 0.0, 1.0) * segments;
  const int j = std::min(static_cast<int>(x), segments - 1);
  const double u = x - j;
  Eigen::Vector3d b0, b1, b2;
  bezier(control, j, b0, b1, b2);
  return (2 * (1 - u) * (b1 - b0) + 2 * u * (b2 - b1)) * segments;
}

ClosestOnCurve closest_on_extended_curve(std::span<const Eigen::Vector3d> control,
                                         const Eigen::Vector3d& p) {
  const int segments = static_cast<int>(control.size()) - 2;
  ClosestOnCurve best{control[0], 0.0, std::numeric_limits<double>::infinity()};
  auto consider = [&](const Eigen::Vector3d& q, double t) {
    const double d = (q - p).norm();
    if (d < best.distance) best = {q, t, d};
  };
  // Start from the nearer end so that far segments are skipped at once.
  consider(control.front(), 0.0);
  consider(control.back(), 1.0);
  // Each segment lies in the convex hull of its Bézier points b0, b1, b2,
  // so in a ball around their mean: |p - mid| - reach bounds its distance
  // from below. The segment of least bound is solved first, and the others
  // are skipped when their bound exceeds the best distance found (most are).
  constexpr int kMaxSorted = 32;
  struct Segment {
    Eigen::Vector3d b0, b1, b2;
    double lower;
  };
  Segment seg[kMaxSorted];
  const bool sorted = segments <= kMaxSorted;
  int first = 0;
  if (sorted) {
    for (int j = 0; j < segments; ++j) {
      Segment& q = seg[j];
      bezier(control, j, q.b0, q.b1, q.b2);
      const Eigen::Vector3d mid = (q.b0 + q.b1 + q.b2) / 3.0;
      const double reach = std::sqrt(std::max({(q.b0 - mid).squaredNorm(), (q.b1 - mid).squaredNorm(),
                                               (q.b2 - mid).squaredNorm()}));
      q.lower = (p - mid).norm() - reach;
      if (q.lower < seg[first].lower) first = j;
    }
  }
  for (int visit = 0; visit < segments; ++visit) {
    // `first`, then every other segment in order.
    const int j = !sorted ? visit : visit == 0 ? first : visit <= first ? visit - 1 : visit;
    Eigen::Vector3d b0, b1, b2;
    if (sorted) {
      if (seg[j].lower > best.distance) continue;
      b0 = seg[j].b0, b1 = seg[j].b1, b2 = seg[j].b2;
    } else {
      bezier(control, j, b0, b1, b2);
      const Eigen::Vector3d mid = (b0 + b1 + b2) / 3.0;
      const double reach = std::sqrt(std::max({(b0 - mid).squaredNorm(), (b1 - mid).squaredNorm(),
                                               (b2 - mid).squaredNorm()}));
      if ((p - mid).norm() - reach > best.distance) continue;
    }
    // b(u) = b0 + 2u e1 + u² e2, e1 = b1 - b0, e2 = b0 - 2 b1 + b2.
    const Eigen::Vector3d e1 = b1 - b0, e2 = b0 - 2 * b1 + b2, r = b0 - p;
    // g(u) = (b(u) - p)·b'(u)/2 = c3 u³ + c2 u² + c1 u + c0.
    const double c3 = e2.dot(e2), c2 = 3 * e1.dot(e2), c1 = 2 * e1.dot(e1) + r.dot(e2),
                 c0 = r.dot(e1);
    auto g = [&](double u) { return ((c3 * u + c2) * u + c1) * u + c0; };
    auto dg = [&](double u) { return (3 * c3 * u + 2 * c2) * u + c1; };
    // Brackets: [0, 1] cut at the critical points of g (roots of dg).
    double cuts[4] = {0, 1, 1, 1};
    int n = 1;
    if (c3 > 0) {
      const double A = 3 * c3, B = 2 * c2, C = c1, disc = B * B - 4 * A * C;
      if (disc > 0) {
        const double s = std::sqrt(disc);
        for (double u : {(-B - s) / (2 * A), (-B + s) / (2 * A)})
          if (u > 0 && u < 1) cuts[n++] = u;
      }
    }
    cuts[n++] = 1;  // already ascending: A > 0 orders the two critical points
    auto at = [&](double u) -> Eigen::Vector3d { return b0 + 2 * u * e1 + u * u * e2; };
    consider(at(0), double(j) / segments);
    consider(at(1), double(j + 1) / segments);
    for (int k = 0; k + 1 < n; ++k) {
      double lo = cuts[k], hi = cuts[k + 1];
      double glo = g(lo), ghi = g(hi);
      if (glo * ghi > 0) continue;  // no root; ends already considered
      double u = 0.5 * (lo + hi);
      for (int it = 0; it < 60 && hi - lo > 1e-15; ++it) {
        const double gu = g(u);
        if ((gu < 0) == (glo < 0)) lo = u, glo = gu; else hi = u;
        const double d = dg(u);
        double next = d != 0 ? u - gu / d : 0.5 * (lo + hi);
        // Safeguard: a Newton step leaving the bracket is replaced by
        // bisection. The bracket is closed, since u itself has just become
        // one of its ends and the converged step stays there.
        if (!(next >= lo && next <= hi)) next = 0.5 * (lo + hi);
        if (std::abs(next - u) < 1e-15) { u = next; break; }
        u = next;
      }
      consider(at(u), (j + u) / segments);
    }
  }
  // Rays along the end tangents.
  const Eigen::Vector3d t0 = control[0] - control[1], t1 = control.back() - control[control.size() - 2];
  for (int end = 0; end < 2; ++end) {
    const Eigen::Vector3d& o = end == 0 ? control.front() : control.back();
    const Eigen::Vector3d& d = end == 0 ? t0 : t1;
    const double len2 = d.squaredNorm();
    if (!(len2 > 0)) continue;
    const double s = (p - o).dot(d) / len2;
    // c'(end) = ±2·segments·d, so s along d is s / (2·segments) in t.
    if (s > 0) consider(o + s * d, end == 0 ? -s / (2 * segments) : 1 + s / (2 * segments));
  }
  return best;
}

}  // namespace hvsa::detail
