#include "proxies/plane.h"
#include "proxies/metric.h"

#include <Eigen/Eigenvalues>
#include <algorithm>
#include <cmath>

namespace hvsa {

void PlaneMoments::add_face(const FaceData& faces, int f) {
  const double a = faces.area[f];
  area += a;
  normal_sum += a * faces.normal[f];
  first += a * faces.barycenter[f];
  const auto& s = faces.second_moment[f];
  second(0, 0) += s[0];
  second(0, 1) += s[1];
  second(0, 2) += s[2];
  second(1, 1) += s[3];
  second(1, 2) += s[4];
  second(2, 2) += s[5];
  second(1, 0) = second(0, 1);
  second(2, 0) = second(0, 2);
  second(2, 1) = second(1, 2);
}

PlaneMoments& PlaneMoments::operator+=(const PlaneMoments& o) {
  area += o.area;
  normal_sum += o.normal_sum;
  first += o.first;
  second += o.second;
  return *this;
}

PlaneMoments plane_moments(const FaceData& faces, std::span<const int> face_ids) {
  PlaneMoments m;
  for (int f : face_ids) m.add_face(faces, f);
  return m;
}

namespace {

Eigen::Vector3d centroid(const PlaneMoments& m) {
  return m.area > 0.0 ? Eigen::Vector3d(m.first / m.area) : Eigen::Vector3d::Zero();
}

Eigen::Matrix3d covariance(const PlaneMoments& m) {
  const Eigen::Vector3d c = centroid(m);
  return m.second - m.area * c * c.transpose();
}

// Mean normal, or +z when the normals cancel or there is no area.
Eigen::Vector3d mean_normal_or_z(const PlaneMoments& m) {
  const double len = m.normal_sum.norm();
  if (len > 1e-12 * std::max(m.area, 1e-300) && len > 0.0) return m.normal_sum / len;
  return Eigen::Vector3d::UnitZ();
}

}  // namespace

Plane fit_plane_l2(const PlaneMoments& m) {
  Plane p;
  p.point = centroid(m);
  if (!(m.area > 0.0)) {
    p.normal = mean_normal_or_z(m);
    return p;
  }
  Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> es(covariance(m));
  const Eigen::Vector3d ev = es.eigenvalues();
  Eigen::Vector3d n = es.eigenvectors().col(0);
  // Collinear data: the two smallest eigenvalues tie, any normal ⟂ the line
  // fits; take the one in that plane closest to the mean normal.
  const double scale = std::max(ev(2), 1e-300);
  if (ev(1) - ev(0) <= 1e-12 * scale) {
    const Eigen::Vector3d line = es.eigenvectors().col(2);
    Eigen::Vector3d mn = mean_normal_or_z(m);
    Eigen::Vector3d cand = mn - line * line.dot(mn);
    if (cand.norm() > 1e-9) n = cand.normalized();
  }
  if (!n.allFinite() || n.norm() < 0.5) n = mean_normal_or_z(m);
  if (n.dot(m.normal_sum) < 0.0) n = -n;
  p.normal = n.normalized();
  return p;
}

Plane fit_plane_l21(const PlaneMoments& m) {
  const double len = m.normal_sum.norm();
  if (len <= 1e-9 * m.area || !(len > 0.0)) return fit_plane_l2(m);
  Plane p;
  p.point = centroid(m);
  p.normal = m.normal_sum / len;
  return p;
}

Plane plane_through_face(const FaceData& faces, int f) {
  Plane p;
  p.point = faces.barycenter[f];
  p.normal = faces.normal[f].squaredNorm() > 0 ? faces.normal[f] : Eigen::Vector3d::UnitZ();
  return p;
}

Plane fit_plane(const PlaneMoments& m, Metric metric) {
  return metric == Metric::L21 ? fit_plane_l21(m) : fit_plane_l2(m);
}

double plane_fit_energy_l21(const PlaneMoments& m) {
  return std::max(0.0, 2.0 * m.area - 2.0 * m.normal_sum.norm());
}

double plane_fit_energy_l2(const PlaneMoments& m) {
  if (!(m.area > 0.0)) return 0.0;
  Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> es(covariance(m), Eigen::EigenvaluesOnly);
  return std::max(0.0, es.eigenvalues()(0));
}

}  // namespace hvsa
