// read_mesh: CGAL 5.5 parses the file into a polygon soup; src/io adds what
// CGAL leaves out (checks, messages with line numbers, crash guards) and turns
// the soup into a hvsa::Mesh (weld, orient, triangulate).
//
// Pipeline:
//   1. extension -> format, whole file read into memory (format.cpp);
//   2. cheap guards on the happy path, where CGAL would crash, hang, allocate
//      what a garbled file announces, or lose data: the PLY header (and its
//      32-bit list lengths), the OFF counts, the floats of a binary STL; OBJ
//      text is adapted (tabs, "l" lines) to what CGAL's reader takes, ASCII
//      STL lower-cased (*_guard.cpp);
//   3. CGAL reads the soup from an in-memory stream (read_soup.cpp);
//   4. our own checks: finite coordinates, indices in range, >= 3 vertices per
//      polygon, at least one polygon (read_soup.cpp);
//   5. only when 3. or 4. failed: a small line scanner (ASCII OFF and OBJ) or a
//      size check (STL) looks for a precise message (*_guard.cpp);
//   6. weld identical points, orient consistently, triangulate polygons
//      (soup.cpp).
//
// What CGAL 5.5 accepts silently and we therefore check ourselves: OFF faces
// with 0..2 vertices and OFF files with no face; OBJ face index n+1 (off by one
// in its range check) and index 0; OBJ "f 1 2 abc" (read as a 2-gon); PLY
// indices out of range; PLY vertex element without x, y or z (reads 0); PLY
// properties of an unknown type (silently dropped, so the data are misread);
// truncated ASCII STL shorter than 84 bytes (reads as an empty file); NaN in a
// binary STL (its point map may merge the NaN point into another one).
// What makes CGAL crash, hang or overflow with assertions off (release builds)
// and is guarded here: PLY "property" before any "element", PLY x/y/z of an
// integer type, PLY halfedge source/target not of type uint, PLY element
// counts beyond the file size, PLY 32-bit list lengths beyond the file size;
// OFF vertex/face counts, polygon sizes and edge counts beyond the file size
// (CGAL resizes its arrays to them up front, and doubles the edge count in an
// int). With assertions on, CGAL throws instead, which read_mesh also catches.
#include "io/read_mesh.h"

#include <algorithm>
#include <exception>
#include <limits>
#include <new>
#include <utility>

#include "hvsa/errors.h"
#include "hvsa/io.h"
#include "io/guard.h"
#include "io/read_soup.h"
#include "io/soup.h"

namespace hvsa {

namespace io {

Mesh read_mesh_from_memory(std::string content, const std::string& path, Format format,
                           const std::function<void(double)>& progress) {
  // Shares of the time as seen on a 1.3M-face binary PLY: loading, checks and
  // parsing 40 %, welding and orienting 60 %, triangulating next to nothing.
  auto tell = [&](double fraction) {
    if (progress) progress(fraction);
  };
  tell(0.1);
  // A UTF-8 byte-order mark (some Windows editors write one) is not content.
  // (A binary STL's 80-byte header may hold anything, but its records hold
  // NUL bytes; an ASCII STL has none.)
  if (content.rfind("\xEF\xBB\xBF", 0) == 0 &&
      (format != Format::stl || content.find('\0') == std::string::npos))
    content.erase(0, 3);
  if (content.empty()) fail(path, "file is empty");
  if (format == Format::ply)
    if (auto problem = check_ply_header(content)) fail(path, *problem);
  if (format == Format::stl)
    if (auto problem = check_binary_stl_coordinates(content)) fail(path, *problem);
  if (format == Format::obj) prepare_obj(content);
  // ASCII STL keywords are case-insensitive in practice ("SOLID", "Facet"),
  // CGAL's reader knows only lower case (else it reads the text as binary).
  if (format == Format::stl) prepare_stl(content);
  // CGAL's OFF reader truncates "3.7" to an index and stops at the declared
  // face count: check every line first (a binary OFF is skipped by the scan).
  if (format == Format::off) {
    if (auto problem = scan_off(content)) fail(path, *problem);
    prepare_off(content);
  }

  const std::string cannot_parse =
      std::string("cannot parse ") + format_name(format) + " content (truncated or garbled file)";
  Soup soup;
  try {
    if (!read_soup(format, content, soup)) {
      if (auto problem = diagnose(format, content)) fail(path, *problem);
      fail(path, cannot_parse);
    }
    if (auto problem = check_soup(soup, format)) {
      if (auto precise = diagnose(format, content)) fail(path, *precise);
      fail(path, *problem);
    }
    content = std::string();
    tell(0.4);

    if (soup.points.size() > static_cast<std::size_t>(std::numeric_limits<int>::max()) ||
        soup.polygons.size() > static_cast<std::size_t>(std::numeric_limits<int>::max()))
      fail(path, "mesh too large (" + std::to_string(soup.points.size()) + " vertices, " +
                     std::to_string(soup.polygons.size()) + " faces)");
    weld(soup);
    tell(0.45);
    orient(soup);
    tell(0.99);
    Mesh mesh;
    triangulate(soup, mesh);
    tell(1.0);
    return mesh;
  } catch (const InputError&) {
    throw;
  } catch (const std::bad_alloc&) {
    fail(path, "not enough memory to read the file");
  } catch (const std::exception& e) {  // a CGAL assertion in the clean-up steps
    std::string what = e.what();
    std::replace(what.begin(), what.end(), '\n', ' ');
    fail(path, "cannot process the mesh (" + what + ")");
  }
}

}  // namespace io

/// Reads OFF, OBJ, PLY or STL through CGAL, checks the result, welds identical
/// points, orients the polygons consistently and triangulates them:
/// triangles are kept, quads are cut along their inner (else shorter) diagonal,
/// larger ones get CGAL's optimal polyline triangulation. Nothing is removed:
/// zero-area, duplicate and non-manifold faces and isolated vertices are kept.
Mesh read_mesh(const std::string& path, const std::function<void(double)>& progress) {
  const io::Format format = io::format_of(path);
  if (progress) progress(0);
  return io::read_mesh_from_memory(io::read_file(path), path, format, progress);
}

}  // namespace hvsa
