// PLY guard, always run (it reads the header, then walks the data without
// storing it). What CGAL 5.5 gets wrong and this guard checks: indices out of
// range are left to check_soup; a vertex element without x, y or z (CGAL reads
// 0); properties of an unknown type (silently dropped, so the data are
// misread); "property" before any "element", x/y/z of an integer type and
// halfedge source/target not of type uint (crashes, hangs); element counts
// and 32-bit list lengths beyond the file size (huge allocations, endless
// loops); items after the declared ones (dropped silently).
#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <string>

#include "io/guard.h"

namespace hvsa::io {
namespace {

struct PlyProperty {
  std::string name, type;  // type of a scalar, or index type of a list
  bool list = false;
  std::string size_type;  // of a list
  std::size_t line = 0;
};

struct PlyElement {
  std::string name;
  std::size_t count = 0;
  std::size_t line = 0;
  std::vector<PlyProperty> properties;
  const PlyProperty* find(std::string_view property) const {
    for (const PlyProperty& p : properties)
      if (p.name == property) return &p;
    return nullptr;
  }
};

// The element names and the index property name CGAL's reader accepts.
bool is_vertex_element(std::string_view name) { return name == "vertex" || name == "vertices"; }
bool is_face_element(std::string_view name) { return name == "face" || name == "faces"; }
bool is_index_property(std::string_view name) { return name == "vertex_indices" || name == "vertex_index"; }

bool is_ply_integer_type(std::string_view t) {
  for (const char* name : {"char", "int8", "uchar", "uint8", "short", "int16", "ushort", "uint16",
                           "int", "int32", "uint", "uint32"})
    if (t == name) return true;
  return false;
}

bool is_ply_float_type(std::string_view t) {
  return t == "float" || t == "float32" || t == "double" || t == "float64";
}

std::size_t ply_type_size(std::string_view t) {
  if (t == "char" || t == "int8" || t == "uchar" || t == "uint8") return 1;
  if (t == "short" || t == "int16" || t == "ushort" || t == "uint16") return 2;
  if (t == "double" || t == "float64") return 8;
  return 4;
}

/// Walks the data of a PLY file through its lists, without storing anything,
/// and reports a list longer than what follows it in the file.
std::optional<Problem> check_ply_data(std::string_view bytes, std::size_t pos,
                                              const std::vector<PlyElement>& elements, bool ascii,
                                              bool big_endian) {
  std::size_t line = 1 + static_cast<std::size_t>(std::count(
                             bytes.begin(), bytes.begin() + static_cast<long>(pos), '\n'));
  const std::string past_the_end = "runs past the end of the file (truncated or garbled file)";
  const auto truncated = [&](const PlyElement& e, std::size_t item) {
    return Problem{0,
                   "PLY data ends inside " + e.name + " " + std::to_string(item) + " (truncated)"};
  };
  // ASCII: the next whitespace-separated token, counting lines.
  const auto next_token = [&](std::string_view& token) {
    while (pos < bytes.size() && is_blank(bytes[pos])) line += bytes[pos++] == '\n';
    const std::size_t start = pos;
    while (pos < bytes.size() && !is_blank(bytes[pos])) ++pos;
    token = bytes.substr(start, pos - start);
    return !token.empty();
  };
  // ASCII: a value of the property's type (CGAL's reader fails on the file
  // without saying where); coordinates finite.
  const PlyElement* element = nullptr;
  std::size_t item = 0;
  const auto check_value = [&](std::string_view token, const PlyProperty& p) -> std::optional<Problem> {
    const std::string where = element->name + " " + std::to_string(item) + " property '" + p.name + "'";
    if (is_ply_float_type(p.type)) {
      const Number n = parse_coordinate(token);
      if (n == Number::garbled) return Problem{line, "expected a number for " + where + ", got " + quote(token)};
      const bool coordinate = is_vertex_element(element->name) &&
                              (p.name == "x" || p.name == "y" || p.name == "z");
      if (n == Number::non_finite && coordinate)
        return Problem{line, "non-finite coordinate " + quote(token) + " in " + element->name + " " +
                                 std::to_string(item)};
      // strtof rounds as a float reader does: 3.4028235e38 is FLT_MAX, 1e39 is inf.
      if (n == Number::ok && (p.type == "float" || p.type == "float32") &&
          !std::isfinite(std::strtof(std::string(token).c_str(), nullptr)))
        return Problem{line, "value " + quote(token) + " of " + where + " does not fit its type float"};
      return std::nullopt;
    }
    long long value = 0;
    if (!parse_integer(token, value))
      return Problem{line, "expected an integer (" + p.type + ") for " + where + ", got " + quote(token)};
    return std::nullopt;
  };
  // ASCII: a face's vertex index in range, with its line (check_soup,
  // after CGAL's reader, can name the face only).
  std::size_t vertices = 0;
  for (const PlyElement& e : elements)
    if (is_vertex_element(e.name)) vertices = e.count;
  const auto check_index = [&](std::string_view token, const PlyElement& e,
                               const PlyProperty& p) -> std::optional<Problem> {
    if (!is_face_element(e.name) || !is_index_property(p.name))
      return std::nullopt;
    long long index = 0;
    if (parse_integer(token, index) && (index < 0 || static_cast<unsigned long long>(index) >= vertices))
      return Problem{line, "face index " + std::string(token) + " out of range in face " + std::to_string(item) +
                               " (file has " + std::to_string(vertices) + " vertices)"};
    return std::nullopt;
  };
  for (const PlyElement& e : elements) {
    element = &e;
    for (item = 0; item < e.count; ++item) {
      for (const PlyProperty& p : e.properties) {
        std::string_view token;
        if (ascii) {
          if (!next_token(token)) return truncated(e, item);
          if (!p.list) {
            if (auto problem = check_value(token, p)) return problem;
            continue;
          }
          long long length = 0;
          if (!parse_integer(token, length) || length < 0 ||
              static_cast<unsigned long long>(length) > (bytes.size() - pos) / 2)
            return Problem{line, "PLY list length " + quote(token) + " in " + e.name + " " +
                                     std::to_string(item) + " " + past_the_end};
          for (long long k = 0; k < length; ++k) {
            if (!next_token(token)) return truncated(e, item);
            if (auto problem = check_value(token, p)) return problem;
            if (auto problem = check_index(token, e, p)) return problem;
          }
          continue;
        }
        if (!p.list) {
          pos += ply_type_size(p.type);
          if (pos > bytes.size()) return truncated(e, item);
          continue;
        }
        const std::size_t width = ply_type_size(p.size_type);
        if (pos + width > bytes.size()) return truncated(e, item);
        std::uint64_t length = 0;
        for (std::size_t k = 0; k < width; ++k) {
          const auto byte =
              static_cast<unsigned char>(bytes[pos + (big_endian ? k : width - 1 - k)]);
          length = (length << 8) | byte;
        }
        const bool negative = p.size_type[0] != 'u' && (length >> (8 * width - 1)) != 0;
        pos += width;
        if (negative || length > (bytes.size() - pos) / ply_type_size(p.type))
          return Problem{0, "PLY list length " +
                                (negative ? std::string("< 0") : std::to_string(length)) + " in " +
                                e.name + " " + std::to_string(item) + " " + past_the_end};
        pos += length * ply_type_size(p.type);
      }
    }
  }
  // CGAL reads the declared items and would drop the rest silently (the
  // header's counts too small); trailing white space is harmless.
  if (ascii) {
    std::string_view token;
    if (next_token(token))
      return Problem{line, "unexpected " + quote(token) + " after the last item the PLY header declares"};
  } else if (bytes.find_first_not_of(" \t\r\n", pos) != std::string_view::npos) {
    return Problem{0, std::to_string(bytes.size() - pos) +
                          " bytes after the last item the PLY header declares"};
  }
  return std::nullopt;
}

}  // namespace

std::optional<Problem> check_ply_header(std::string_view bytes) {
  Lines lines(bytes);
  std::string_view line;
  if (!lines.next(line) || split(line).size() != 1 || split(line)[0] != "ply")
    return Problem{1, "not a PLY file (the first line is not 'ply')"};
  if (!lines.next(line)) return Problem{0, "PLY header has no format line (truncated)"};
  bool ascii = false, big_endian = false;
  {
    const auto tokens = split(line);
    if (tokens.size() != 3 || tokens[0] != "format")
      return Problem{2, "garbled PLY header line " + quote(line) + " (expected the format)"};
    ascii = tokens[1] == "ascii";
    big_endian = tokens[1] == "binary_big_endian";
    if (tokens[1] != "ascii" && tokens[1] != "binary_little_endian" &&
        tokens[1] != "binary_big_endian")
      return Problem{2, "unknown PLY format " + quote(tokens[1]) +
                            " (expected ascii, binary_little_endian or binary_big_endian)"};
  }

  std::vector<PlyElement> elements;
  std::size_t data_start = 0;
  for (;;) {
    if (!lines.next(line))
      return Problem{0, "PLY header has no end_header line (truncated or garbled file)"};
    const auto tokens = split(line);
    const std::size_t at = lines.number();
    const Problem garbled{at, "garbled PLY header line " + quote(line)};
    if (tokens.empty()) return garbled;
    if (tokens[0] == "comment" || tokens[0] == "obj_info") continue;
    if (tokens[0] == "end_header") {
      if (tokens.size() != 1) return garbled;
      data_start = lines.offset();
      break;
    }
    if (tokens[0] == "element") {
      long long count = 0;
      if (tokens.size() != 3 || !parse_integer(tokens[2], count) || count < 0) return garbled;
      elements.push_back({std::string(tokens[1]), static_cast<std::size_t>(count), at, {}});
    } else if (tokens[0] == "property") {
      if (elements.empty()) return garbled;
      PlyProperty property;
      property.line = at;
      if (tokens.size() >= 2 && tokens[1] == "list") {
        if (tokens.size() != 5) return garbled;
        if (!is_ply_integer_type(tokens[2]))
          return Problem{at, "unsupported PLY list size type " + quote(tokens[2])};
        if (!is_ply_integer_type(tokens[3]) && !is_ply_float_type(tokens[3]))
          return Problem{at, "unknown PLY property type " + quote(tokens[3])};
        property.list = true;
        property.size_type = tokens[2];
        property.type = tokens[3];
        property.name = tokens[4];
      } else {
        if (tokens.size() != 3) return garbled;
        if (!is_ply_integer_type(tokens[1]) && !is_ply_float_type(tokens[1]))
          return Problem{at, "unknown PLY property type " + quote(tokens[1])};
        property.type = tokens[1];
        property.name = tokens[2];
      }
      elements.back().properties.push_back(property);
    } else {
      return garbled;
    }
  }

  // Every item takes at least one byte: a larger count cannot be honest, and
  // CGAL would loop over it (forever for an element without properties).
  const std::size_t remaining = bytes.size() - data_start;
  for (const PlyElement& e : elements)
    if (e.count > remaining)
      return Problem{e.line, "PLY header announces " + std::to_string(e.count) + " " + e.name +
                                 " items but only " + std::to_string(remaining) +
                                 " bytes of data follow (truncated)"};

  bool has_vertices = false;
  for (const PlyElement& e : elements) {
    if (is_vertex_element(e.name)) {
      has_vertices = true;
      for (const char* axis : {"x", "y", "z"}) {
        const PlyProperty* p = e.find(axis);
        if (!p) return Problem{e.line, "PLY " + e.name + " element has no property '" + axis + "'"};
        if (p->list || !is_ply_float_type(p->type))
          return Problem{p->line, "PLY vertex property '" + p->name + "' has type " +
                                      (p->list ? "list" : p->type) + " (expected float or double)"};
      }
    } else if (is_face_element(e.name)) {
      const PlyProperty* p = e.find("vertex_indices");
      if (!p) p = e.find("vertex_index");
      if (!p) return Problem{e.line, "PLY " + e.name + " element has no vertex_indices property"};
      if (!p->list ||
          (p->type != "int" && p->type != "int32" && p->type != "uint" && p->type != "uint32"))
        return Problem{p->line, "PLY face property '" + p->name +
                                    "' must be a list of int or uint (got " +
                                    (p->list ? "list of " + p->type : p->type) + ")"};
    } else if (e.name == "halfedge") {
      for (const char* end : {"source", "target"}) {
        const PlyProperty* p = e.find(end);
        if (p && (p->list || (p->type != "uint" && p->type != "uint32")))
          return Problem{p->line, "unsupported PLY halfedge property '" + p->name + "' of type " +
                                      p->type + " (expected uint)"};
      }
    }
  }
  if (!has_vertices) return Problem{0, "PLY file has no vertex element"};

  // Walk the data before CGAL reads it: CGAL resizes a list to the length
  // written in the file (32-bit lengths could ask for gigabytes) and ignores
  // what follows the declared items.
  return check_ply_data(bytes, data_start, elements, ascii, big_endian);
}

}  // namespace hvsa::io
