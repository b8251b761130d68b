#include "proxies/bspline.h"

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

ExtendedCurve::ExtendedCurve(std::span<const Eigen::Vector3d> control) {
  const int segments = static_cast<int>(control.size()) - 2;
  Segment* out = local_;
  if (segments > kLocal) {
    more_.resize(segments);
    out = more_.data();
  }
  segments_ = out;
  num_segments_ = segments;
  for (int j = 0; j < segments; ++j) {
    Eigen::Vector3d b0, b1, b2;
    bezier(control, j, b0, b1, b2);
    Segment& q = out[j];
    q.b0 = b0, q.e1 = b1 - b0, q.e2 = b0 - 2 * b1 + b2;
    // The segment lies in the convex hull of b0, b1, b2, so in this ball.
    q.mid = (b0 + b1 + b2) / 3.0;
    q.reach = std::sqrt(std::max({(b0 - q.mid).squaredNorm(), (b1 - q.mid).squaredNorm(),
                                  (b2 - q.mid).squaredNorm()}));
  }
  front_ = control.front(), back_ = control.back();
  front_dir_ = control[0] - control[1];
  back_dir_ = control.back() - control[control.size() - 2];
}

ClosestOnCurve ExtendedCurve::closest(const Eigen::Vector3d& p) const {
  const int segments = num_segments_;
  ClosestOnCurve best{front_, 0.0, std::numeric_limits<double>::infinity()};
  auto consider = [&](const Eigen::Vector3d& q, double t) {
    const double d = (q - p).norm();
    if (d < best.distance) best = {q, t, d};
  };
  consider(front_, 0.0);
  consider(back_, 1.0);
  // |p - mid| - reach bounds a segment's distance from below: the segment of
  // least bound is solved first, and the others are skipped when their bound
  // exceeds the best distance found (most are). Bounds of up to kSorted
  // segments are kept on the stack; beyond, segments are taken in order.
  constexpr int kSorted = 32;
  double lower[kSorted];
  const bool sorted = segments <= kSorted;
  int first = 0;
  if (sorted)
    for (int j = 0; j < segments; ++j) {
      lower[j] = (p - segments_[j].mid).norm() - segments_[j].reach;
      if (lower[j] < lower[first]) first = j;
    }
  for (int visit = 0; visit < segments; ++visit) {
    // `first`, then every other segment in order.
    const int j = !sorted ? visit : visit == 0 ? first : visit <= first ? visit - 1 : visit;
    const Segment& q = segments_[j];
    const double bound = sorted ? lower[j] : (p - q.mid).norm() - q.reach;
    if (bound > best.distance) continue;
    const Eigen::Vector3d &b0 = q.b0, &e1 = q.e1, &e2 = q.e2, r = b0 - p;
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
  for (int end = 0; end < 2; ++end) {
    const Eigen::Vector3d& o = end == 0 ? front_ : back_;
    const Eigen::Vector3d& d = end == 0 ? front_dir_ : back_dir_;
    const double len2 = d.squaredNorm();
    if (!(len2 > 0)) continue;
    const double s = (p - o).dot(d) / len2;
    // c'(end) = ±2·segments·d, so s along d is s / (2·segments) in t.
    if (s > 0) consider(o + s * d, end == 0 ? -s / (2 * segments) : 1 + s / (2 * segments));
  }
  return best;
}

ClosestOnCurve closest_on_extended_curve(std::span<const Eigen::Vector3d> control,
                                         const Eigen::Vector3d& p) {
  return ExtendedCurve(control).closest(p);
}

}  // namespace hvsa::detail
