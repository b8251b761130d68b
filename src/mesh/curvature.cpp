#include "mesh/curvature.h"

#include <Eigen/Eigenvalues>
#include <algorithm>
#include <cmath>
#include <cstdint>

namespace hvsa {

std::vector<VertexCurvature> curvature_tensor(const Mesh& mesh, int rings) {
  const int nv = static_cast<int>(mesh.num_vertices()), nf = static_cast<int>(mesh.num_faces());
  // Face normals/areas, vertex → faces in compressed rows.
  std::vector<Eigen::Vector3d> fn(nf);
  std::vector<double> fa(nf);
  for (int f = 0; f < nf; ++f) {
    const auto& t = mesh.triangles[f];
    const Eigen::Vector3d n =
        (mesh.positions[t[1]] - mesh.positions[t[0]]).cross(mesh.positions[t[2]] - mesh.positions[t[0]]);
    fa[f] = 0.5 * n.norm();
    fn[f] = fa[f] > 0 ? Eigen::Vector3d(n.normalized()) : Eigen::Vector3d::Zero();
  }
  std::vector<int> vf_off(nv + 1, 0), vf;
  for (const auto& t : mesh.triangles)
    for (int v : t) ++vf_off[v + 1];
  for (int v = 0; v < nv; ++v) vf_off[v + 1] += vf_off[v];
  vf.resize(vf_off[nv]);
  {
    std::vector<int> fill(vf_off.begin(), vf_off.end() - 1);
    for (int f = 0; f < nf; ++f)
      for (int v : mesh.triangles[f]) vf[fill[v]++] = f;
  }
  // Edges with exactly two faces: per edge the tensor term β|e| ē ēᵀ.
  struct EdgeFace {
    std::uint64_t key;
    int face;
  };
  std::vector<EdgeFace> ef;
  ef.reserve(3 * nf);
  for (int f = 0; f < nf; ++f)
    for (int k = 0; k < 3; ++k) {
      int u = mesh.triangles[f][k], w = mesh.triangles[f][(k + 1) % 3];
      if (u == w) continue;
      if (u > w) std::swap(u, w);
      ef.push_back({(std::uint64_t(u) << 32) | std::uint32_t(w), f});
    }
  std::sort(ef.begin(), ef.end(), [](auto& a, auto& b) { return a.key < b.key; });
  // Per face, the edge terms of its three edges (each manifold edge's term
  // shared by its two faces; a face accumulates half of each so that a ring's
  // sum over faces counts interior edges once).
  std::vector<Eigen::Matrix3d> face_term(nf, Eigen::Matrix3d::Zero());
  for (std::size_t i = 0; i < ef.size();) {
    std::size_t j = i;
    while (j < ef.size() && ef[j].key == ef[i].key) ++j;
    if (j - i == 2) {
      const int f1 = ef[i].face, f2 = ef[i + 1].face;
      const int u = int(ef[i].key >> 32), w = int(ef[i].key & 0xffffffffu);
      const Eigen::Vector3d e = mesh.positions[w] - mesh.positions[u];
      const double len = e.norm();
      if (len > 0 && fa[f1] > 0 && fa[f2] > 0) {
        const Eigen::Vector3d ed = e / len;
        // Signed dihedral angle: positive where the surface bends away from
        // the normals (convex). Orientation-independent test: the other
        // vertex of f2 lies below f1's plane.
        const double cosb = std::clamp(fn[f1].dot(fn[f2]), -1.0, 1.0);
        double beta = std::acos(cosb);
        int other = -1;
        for (int v : mesh.triangles[f2])
          if (v != u && v != w) other = v;
        if (other >= 0 && fn[f1].dot(mesh.positions[other] - mesh.positions[u]) > 0) beta = -beta;
        const Eigen::Matrix3d term = (0.5 * beta * len) * (ed * ed.transpose());
        face_term[f1] += term;
        face_term[f2] += term;
      }
    }
    i = j;
  }
  std::vector<VertexCurvature> out(nv);
  std::vector<int> stamp(nf, -1), ring, next;
  for (int v = 0; v < nv; ++v) {
    // Faces of the k-ring by breadth-first growth through shared vertices.
    ring.assign(vf.begin() + vf_off[v], vf.begin() + vf_off[v + 1]);
    for (int f : ring) stamp[f] = v;
    std::size_t frontier = 0;
    for (int r = 1; r < rings; ++r) {
      const std::size_t end = ring.size();
      for (std::size_t i = frontier; i < end; ++i)
        for (int u : mesh.triangles[ring[i]])
          for (int k = vf_off[u]; k < vf_off[u + 1]; ++k)
            if (stamp[vf[k]] != v) {
              stamp[vf[k]] = v;
              ring.push_back(vf[k]);
            }
      frontier = end;
    }
    Eigen::Matrix3d T = Eigen::Matrix3d::Zero();
    Eigen::Vector3d normal = Eigen::Vector3d::Zero();
    double area = 0;
    for (int f : ring) {
      T += face_term[f];
      area += fa[f];
    }
    for (int k = vf_off[v]; k < vf_off[v + 1]; ++k) normal += fa[vf[k]] * fn[vf[k]];
    VertexCurvature& c = out[v];
    if (!(area > 0) || !(normal.norm() > 0)) continue;
    T /= area;
    c.normal = normal.normalized();
    Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> es(T);
    // The eigenvector closest to the normal is the normal direction; the
    // other two are tangent.
    int ni = 0;
    for (int i = 1; i < 3; ++i)
      if (std::abs(es.eigenvectors().col(i).dot(c.normal)) >
          std::abs(es.eigenvectors().col(ni).dot(c.normal)))
        ni = i;
    const int a = (ni + 1) % 3, b = (ni + 2) % 3;
    // Each eigenvalue is a principal curvature whose direction is the *other*
    // tangent eigenvector. The eigenvector of the larger |λ| is therefore the
    // direction of least |curvature| (a cylinder's axis).
    const int big = std::abs(es.eigenvalues()(a)) >= std::abs(es.eigenvalues()(b)) ? a : b;
    const int small = big == a ? b : a;
    const double k_of_small_dir = es.eigenvalues()(big), k_of_big_dir = es.eigenvalues()(small);
    const Eigen::Vector3d small_dir = es.eigenvectors().col(small), big_dir = es.eigenvectors().col(big);
    c.dir_least = big_dir;
    if (k_of_small_dir <= k_of_big_dir) {
      c.k_min = k_of_small_dir, c.dir_min = small_dir, c.k_max = k_of_big_dir, c.dir_max = big_dir;
    } else {
      c.k_min = k_of_big_dir, c.dir_min = big_dir, c.k_max = k_of_small_dir, c.dir_max = small_dir;
    }
    c.valid = true;
  }
  return out;
}

}  // namespace hvsa
