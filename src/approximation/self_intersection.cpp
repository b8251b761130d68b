// Self-intersections through CGAL. See self_intersection.h.
#include "approximation/self_intersection.h"

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Polygon_mesh_processing/self_intersections.h>
#include <CGAL/Surface_mesh.h>

#include <algorithm>
#include <iterator>
#include <utility>

namespace hvsa::detail {

std::vector<int> self_intersecting_triangles(const std::vector<Eigen::Vector3d>& positions,
                                             const std::vector<std::array<int, 3>>& triangles) {
  // Exact predicates: with plain doubles the test reported crossings that
  // are not there (74 triangles of OpenCASCADE's sample shape.stl, remeshed
  // to itself; none with exact predicates, none by an independent check).
  using K = CGAL::Exact_predicates_inexact_constructions_kernel;
  using SurfaceMesh = CGAL::Surface_mesh<K::Point_3>;
  SurfaceMesh sm;
  std::vector<SurfaceMesh::Vertex_index> vertex;
  vertex.reserve(positions.size());
  for (const auto& p : positions) vertex.push_back(sm.add_vertex(K::Point_3(p.x(), p.y(), p.z())));
  // Surface_mesh takes manifold faces only: a triangle it refuses (only on
  // non-manifold output) goes unchecked.
  std::vector<int> original;
  for (std::size_t t = 0; t < triangles.size(); ++t) {
    const auto& tri = triangles[t];
    if (tri[0] == tri[1] || tri[1] == tri[2] || tri[0] == tri[2]) continue;
    if (sm.add_face(vertex[tri[0]], vertex[tri[1]], vertex[tri[2]]) != SurfaceMesh::null_face())
      original.push_back(int(t));
  }
  std::vector<std::pair<SurfaceMesh::Face_index, SurfaceMesh::Face_index>> pairs;
  CGAL::Polygon_mesh_processing::self_intersections(sm, std::back_inserter(pairs));
  std::vector<int> out;
  for (const auto& [a, b] : pairs) {
    out.push_back(original[std::size_t(a)]);
    out.push_back(original[std::size_t(b)]);
  }
  std::sort(out.begin(), out.end());
  out.erase(std::unique(out.begin(), out.end()), out.end());
  return out;
}

}  // namespace hvsa::detail
