#include "io/read_soup.h"

#include <CGAL/IO/OBJ.h>
#include <CGAL/IO/OFF.h>
#include <CGAL/IO/PLY.h>
#include <CGAL/IO/STL.h>

#include <algorithm>
#include <cmath>
#include <exception>
#include <new>
#include <sstream>
#include <string>
#include <utility>

namespace hvsa::io {
namespace {

bool off_header_is_plausible(std::istream& in, std::size_t size) {
  const CGAL::File_scanner_OFF header(in);
  if (!in) return false;
  // Each vertex takes at least 5 bytes ("0 0 0" or 12 in binary), each face at
  // least 2 ("0\n"); CGAL resizes its arrays to the announced counts up front.
  const std::size_t nv = header.size_of_vertices(), nf = header.size_of_facets();
  if (!(nv <= size && nf <= size && 5 * nv + 2 * nf <= size + 1)) return false;
  // An ASCII nOFF file is not scanned line by line (scan_off): CGAL casts the
  // numbers of each face line (size, vertex indices), read as doubles, to
  // std::size_t, which is undefined for a negative or huge value. The lines are found the way
  // CGAL's scanner finds them (comments skipped, one vertex or face a line).
  if (header.n_dimensional() && !header.binary()) {
    std::string line;
    for (std::size_t k = 0; k < nv + nf; ++k) {
      in >> CGAL::skip_comment_OFF;
      if (!std::getline(in, line)) return true;  // CGAL fails by itself
      if (k < nv) continue;
      std::istringstream entries(line.substr(0, line.find('#')));
      double count = 0;
      if (!(entries >> count)) return true;
      if (!(count > -1.0 && count < 0x1p64)) return false;
      // ... and the vertex indices that follow, likewise.
      double index = 0;
      for (double i = 0; i < count && entries >> index; ++i)
        if (!(index > -1.0 && index < 0x1p64)) return false;
    }
  }
  return true;
}

std::string format_index(std::size_t index) {
  // Negative indices of a PLY file arrive wrapped around.
  if (index > static_cast<std::size_t>(std::numeric_limits<long long>::max()))
    return std::to_string(static_cast<long long>(index));
  return std::to_string(index);
}

}  // namespace

bool read_soup(Format format, std::string& content, Soup& soup) {
  const std::size_t size = content.size();
  if (format == Format::off && !off_counts_are_sane(content)) return false;
  struct LimitPolygons {
    explicit LimitPolygons(std::size_t limit) { polygon_size_limit = limit; }
    ~LimitPolygons() { polygon_size_limit = std::numeric_limits<std::size_t>::max(); }
  } limit(size / 2 + 3);
  std::istringstream in(std::move(content), std::ios::in | std::ios::binary);
  bool ok = false;
  try {
    const auto np = CGAL::parameters::verbose(false);
    switch (format) {
      case Format::off:
        ok = off_header_is_plausible(in, size);
        if (ok) {
          in.clear();
          in.seekg(0);
          ok = CGAL::IO::read_OFF(in, soup.points, soup.polygons, np);
        }
        break;
      case Format::obj:
        ok = CGAL::IO::read_OBJ(in, soup.points, soup.polygons, np);
        break;
      case Format::ply:
        ok = CGAL::IO::read_PLY(in, soup.points, soup.polygons, np);
        break;
      case Format::stl:
        ok = CGAL::IO::read_STL(in, soup.points, soup.polygons, np);
        break;
    }
  } catch (const std::bad_alloc&) {
    content = std::move(in).str();
    throw;
  } catch (const std::exception&) {  // CGAL::Failure_exception, std::length_error, ...
    ok = false;
  }
  content = std::move(in).str();
  return ok;
}

std::optional<Problem> check_soup(const Soup& soup, Format format) {
  for (std::size_t v = 0; v < soup.points.size(); ++v) {
    const Point& p = soup.points[v];
    for (int axis = 0; axis < 3; ++axis) {
      if (std::isfinite(p[axis])) continue;
      std::ostringstream value;
      value << p[axis];
      std::string where = "vertex " + std::to_string(v);
      if (format == Format::stl) {  // STL has no vertex list: name the triangle
        for (std::size_t f = 0; f < soup.polygons.size(); ++f)
          if (std::count(soup.polygons[f].begin(), soup.polygons[f].end(), v)) {
            where = "triangle " + std::to_string(f);
            break;
          }
      }
      return Problem{0, "non-finite coordinate " + value.str() + " in " + where};
    }
  }
  for (std::size_t f = 0; f < soup.polygons.size(); ++f) {
    const Polygon& polygon = soup.polygons[f];
    for (std::size_t index : polygon)
      if (index >= soup.points.size())
        return Problem{0, "face index " + format_index(index) + " out of range in face " +
                              std::to_string(f) + " (file has " +
                              std::to_string(soup.points.size()) + " vertices)"};
    if (polygon.size() < 3)
      return Problem{0, "face " + std::to_string(f) + " has only " +
                            std::to_string(polygon.size()) + " vertices"};
  }
  if (soup.polygons.empty()) return Problem{0, "mesh has no faces"};
  return std::nullopt;
}

}  // namespace hvsa::io
