#include "detail/bounding_box.h"
#include "mesh/face_data.h"

#include <Eigen/Geometry>

namespace hvsa {

std::array<double, 6> triangle_second_moment(const Eigen::Vector3d& a, const Eigen::Vector3d& b,
                                             const Eigen::Vector3d& c) {
  // ∫_T x_i x_j dA = |T|/12 (Σ_k v_k,i v_k,j + s_i s_j), s = a + b + c.
  const double area = 0.5 * (b - a).cross(c - a).norm();
  const Eigen::Vector3d s = a + b + c;
  const Eigen::Matrix3d m =
      (a * a.transpose() + b * b.transpose() + c * c.transpose() + s * s.transpose()) *
      (area / 12.0);
  return {m(0, 0), m(0, 1), m(0, 2), m(1, 1), m(1, 2), m(2, 2)};
}

CentredGeometry centred_geometry(const Mesh& mesh) {
  CentredGeometry g;
  g.origin = detail::bounding_box(mesh.positions, mesh.triangles).centre();
  g.positions.reserve(mesh.positions.size());
  for (const auto& p : mesh.positions) g.positions.push_back(p - g.origin);
  g.area.resize(mesh.triangles.size());
  for (std::size_t f = 0; f < mesh.triangles.size(); ++f) {
    const auto& t = mesh.triangles[f];
    const Eigen::Vector3d& a = g.positions[t[0]];
    g.area[f] = 0.5 * (g.positions[t[1]] - a).cross(g.positions[t[2]] - a).norm();
  }
  return g;
}

FaceData compute_face_data(const Mesh& mesh) {
  CentredGeometry g = centred_geometry(mesh);
  FaceData d;
  d.origin = g.origin;
  d.positions = std::move(g.positions);
  d.area = std::move(g.area);
  d.triangles = mesh.triangles;
  const std::size_t nf = mesh.triangles.size();
  d.normal.resize(nf);
  d.barycenter.resize(nf);
  d.second_moment.resize(nf);
  for (std::size_t f = 0; f < nf; ++f) {
    const auto& t = mesh.triangles[f];
    const Eigen::Vector3d& a = d.positions[t[0]];
    const Eigen::Vector3d& b = d.positions[t[1]];
    const Eigen::Vector3d& c = d.positions[t[2]];
    const Eigen::Vector3d n = (b - a).cross(c - a);
    const double len = n.norm();
    // A zero-area face has no normal; it also has no weight anywhere.
    d.normal[f] = len > 0.0 ? Eigen::Vector3d(n / len) : Eigen::Vector3d::Zero();
    d.barycenter[f] = (a + b + c) / 3.0;
    d.second_moment[f] = triangle_second_moment(a, b, c);
  }
  return d;
}

std::vector<double> face_areas(const Mesh& mesh) {
  // Computed in the engine's centred frame, so that they match its own.
  return centred_geometry(mesh).area;
}

}  // namespace hvsa
