// The polygon soup CGAL reads a file into, and its repair into a hvsa::Mesh:
// weld identical points, orient the polygons consistently, triangulate them.
// Nothing here knows about file formats.
#pragma once
#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>

#include <cstddef>
#include <limits>
#include <memory>
#include <stdexcept>
#include <vector>

#include "hvsa/mesh.h"

namespace hvsa::io {

using Point = CGAL::Exact_predicates_inexact_constructions_kernel::Point_3;

/// The longest polygon the file being read can hold (a polygon of n vertices
/// takes at least 2n bytes). CGAL's OFF reader resizes a polygon to the vertex
/// count written in the file before it reads the indices: capping the
/// allocation turns a face line "99999999999 0 1 2" into a parse error instead
/// of a huge allocation.
inline thread_local std::size_t polygon_size_limit = std::numeric_limits<std::size_t>::max();

template <class T>
struct PolygonAllocator {
  using value_type = T;
  PolygonAllocator() = default;
  template <class U>
  PolygonAllocator(const PolygonAllocator<U>&) noexcept {}
  T* allocate(std::size_t n) {
    if (n > polygon_size_limit) throw std::length_error("polygon longer than the file");
    return std::allocator<T>().allocate(n);
  }
  void deallocate(T* p, std::size_t n) noexcept { std::allocator<T>().deallocate(p, n); }
  friend bool operator==(const PolygonAllocator&, const PolygonAllocator&) { return true; }
};

using Polygon = std::vector<std::size_t, PolygonAllocator<std::size_t>>;

struct Soup {
  std::vector<Point> points;
  std::vector<Polygon> polygons;
};

/// Merges identical points (STL soups, duplicated vertices), CGAL's
/// merge_duplicate_points_in_polygon_soup.
void weld(Soup& soup);

/// Orients the polygons consistently where the surface allows it, keeping
/// polygon count, order and vertex indices.
/// - Polygons with a repeated vertex index (degenerate, possibly only after
///   welding) are left out of CGAL's orientation and kept as they are.
/// - orient_polygon_soup keeps the orientation of the first polygon of each
///   component and propagates it, so one inward face listed first would turn a
///   whole closed mesh inside out. We therefore flip back every consistently
///   oriented component in which CGAL reversed more than half of the polygons:
///   the input's majority orientation wins.
/// - CGAL duplicates points at non-manifold vertices; the copies are mapped
///   back to the original vertex, so the vertex set stays the welded input.
void orient(Soup& soup);

/// Triangulates the polygons into `mesh`: triangles are kept, quads are cut
/// along their inner (else shorter) diagonal, larger ones get CGAL's optimal
/// polyline triangulation (a fan beyond 200 vertices or when it fails).
/// Mesh::source_face is set when a polygon gave more than one triangle.
void triangulate(const Soup& soup, Mesh& mesh);

}  // namespace hvsa::io
