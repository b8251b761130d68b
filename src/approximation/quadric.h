// Garland–Heckbert error quadrics [GH97]: Q(x) = xᵀAx + 2bᵀx + c, the sum of
// weighted squared distances of x from a set of planes, in 10 doubles.
#pragma once
#include <Eigen/Core>
#include <Eigen/Eigenvalues>
#include <cmath>

namespace hvsa::detail {

struct Quadric {
  // Upper triangle of A, then b, then c.
  double a00 = 0, a01 = 0, a02 = 0, a11 = 0, a12 = 0, a22 = 0;
  double b0 = 0, b1 = 0, b2 = 0, c = 0;

  /// weight × (n·x + d)², for a unit normal n.
  static Quadric plane(const Eigen::Vector3d& n, double d, double weight) {
    Quadric q;
    q.a00 = weight * n.x() * n.x();
    q.a01 = weight * n.x() * n.y();
    q.a02 = weight * n.x() * n.z();
    q.a11 = weight * n.y() * n.y();
    q.a12 = weight * n.y() * n.z();
    q.a22 = weight * n.z() * n.z();
    q.b0 = weight * n.x() * d;
    q.b1 = weight * n.y() * d;
    q.b2 = weight * n.z() * d;
    q.c = weight * d * d;
    return q;
  }

  Quadric& operator+=(const Quadric& o) {
    a00 += o.a00, a01 += o.a01, a02 += o.a02, a11 += o.a11, a12 += o.a12, a22 += o.a22;
    b0 += o.b0, b1 += o.b1, b2 += o.b2, c += o.c;
    return *this;
  }
  friend Quadric operator+(Quadric a, const Quadric& b) { return a += b; }
  Quadric& operator-=(const Quadric& o) {
    a00 -= o.a00, a01 -= o.a01, a02 -= o.a02, a11 -= o.a11, a12 -= o.a12, a22 -= o.a22;
    b0 -= o.b0, b1 -= o.b1, b2 -= o.b2, c -= o.c;
    return *this;
  }
  friend Quadric operator-(Quadric a, const Quadric& b) { return a -= b; }

  Eigen::Matrix3d A() const {
    Eigen::Matrix3d m;
    m << a00, a01, a02, a01, a11, a12, a02, a12, a22;
    return m;
  }
  Eigen::Vector3d b() const { return {b0, b1, b2}; }

  /// Q(x), clamped at 0 (rounding can make it slightly negative).
  double operator()(const Eigen::Vector3d& x) const {
    const double v = x.x() * (a00 * x.x() + 2 * (a01 * x.y() + a02 * x.z() + b0)) +
                     x.y() * (a11 * x.y() + 2 * (a12 * x.z() + b1)) +
                     x.z() * (a22 * x.z() + 2 * b2) + c;
    return v > 0 ? v : 0.0;
  }

  /// Sum of the plane weights (the trace of A for unit normals): the area a
  /// face quadric stands for.
  double weight() const { return a00 + a11 + a22; }

  /// The minimiser of Q nearest to `reference`: Ax = −b solved in A's
  /// eigenbasis with eigenvalues below `rcond` × the largest left out, so a
  /// flat or cylindrical neighbourhood, whose quadric is (nearly) singular,
  /// moves the reference only across the directions it constrains
  /// (Lindstrom's truncated solve). A zero quadric returns the reference.
  Eigen::Vector3d minimiser(const Eigen::Vector3d& reference, double rcond = 1e-3) const {
    Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> eig;
    eig.computeDirect(A());
    const Eigen::Vector3d lambda = eig.eigenvalues();
    const double largest = std::max(std::abs(lambda(0)), std::abs(lambda(2)));
    if (!(largest > 0) || !std::isfinite(largest)) return reference;
    const Eigen::Vector3d residual = -b() - A() * reference;
    Eigen::Vector3d x = reference;
    for (int i = 0; i < 3; ++i)
      if (lambda(i) > rcond * largest) {
        const Eigen::Vector3d v = eig.eigenvectors().col(i);
        x += v * (v.dot(residual) / lambda(i));
      }
    return x.allFinite() ? x : reference;
  }
};

}  // namespace hvsa::detail
