// Mesh files written byte by byte for the reader tests: a unit cube in every
// format read_mesh supports, binary writers (STL, PLY), and the catalogue of
// bad inputs with the phrase each must produce. Header-only, so that any test
// (io_test, cli_test) can include it without extra sources.
#pragma once
#include <unistd.h>

#include <array>
#include <bit>
#include <cstdint>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <stdexcept>
#include <string>
#include <vector>

namespace hvsa::test {

using Vertex = std::array<float, 3>;
using Face = std::vector<int>;

// ---------------------------------------------------------------------------
// Files and folders.

/// Writes `bytes` to `path` exactly (binary mode). Throws on failure.
inline void write_file(const std::filesystem::path& path, const std::string& bytes) {
  std::ofstream out(path, std::ios::binary | std::ios::trunc);
  out.write(bytes.data(), static_cast<std::streamsize>(bytes.size()));
  if (!out) throw std::runtime_error("cannot write " + path.string());
}

/// A fresh folder temp_directory_path()/"<prefix>_<pid>", removed with its content on destruction.
class TempDir {
 public:
  explicit TempDir(const std::string& prefix = "hvsa_io_test")
      : path_(std::filesystem::temp_directory_path() /
              (prefix + "_" + std::to_string(::getpid()))) {
    std::filesystem::remove_all(path_);
    std::filesystem::create_directories(path_);
  }
  ~TempDir() {
    std::error_code ignored;
    std::filesystem::remove_all(path_, ignored);
  }
  TempDir(const TempDir&) = delete;
  TempDir& operator=(const TempDir&) = delete;

  const std::filesystem::path& path() const { return path_; }
  /// Writes `bytes` to the file `name` in the folder and returns its path.
  std::string write(const std::string& name, const std::string& bytes) const {
    write_file(path_ / name, bytes);
    return (path_ / name).string();
  }

 private:
  std::filesystem::path path_;
};

// ---------------------------------------------------------------------------
// The unit cube [0,1]^3, faces counter-clockwise seen from outside.

inline const std::vector<Vertex>& cube_vertices() {
  static const std::vector<Vertex> v = {{0, 0, 0}, {1, 0, 0}, {1, 1, 0}, {0, 1, 0},
                                        {0, 0, 1}, {1, 0, 1}, {1, 1, 1}, {0, 1, 1}};
  return v;
}

inline const std::vector<Face>& cube_quads() {
  static const std::vector<Face> f = {{0, 3, 2, 1}, {4, 5, 6, 7}, {0, 1, 5, 4},
                                      {2, 3, 7, 6}, {0, 4, 7, 3}, {1, 2, 6, 5}};
  return f;
}

/// Each quad (a, b, c, d) as (a, b, c), (a, c, d).
inline std::vector<Face> cube_triangles() {
  std::vector<Face> t;
  for (const Face& q : cube_quads()) {
    t.push_back({q[0], q[1], q[2]});
    t.push_back({q[0], q[2], q[3]});
  }
  return t;
}

/// The cube as triangle soup (three points per triangle).
inline std::vector<std::array<Vertex, 3>> cube_soup() {
  std::vector<std::array<Vertex, 3>> soup;
  for (const Face& t : cube_triangles())
    soup.push_back({cube_vertices()[t[0]], cube_vertices()[t[1]], cube_vertices()[t[2]]});
  return soup;
}

inline std::string vertex_line(const std::string& prefix, const Vertex& v) {
  std::ostringstream s;
  s << prefix << v[0] << ' ' << v[1] << ' ' << v[2] << '\n';
  return s.str();
}

/// ASCII OFF: line 1 "OFF", line 2 the counts, then one line per vertex, then one per face.
inline std::string off_text(const std::vector<Vertex>& vertices, const std::vector<Face>& faces) {
  std::string s =
      "OFF\n" + std::to_string(vertices.size()) + " " + std::to_string(faces.size()) + " 0\n";
  for (const Vertex& v : vertices) s += vertex_line("", v);
  for (const Face& f : faces) {
    s += std::to_string(f.size());
    for (int i : f) (s += ' ') += std::to_string(i);
    s += '\n';
  }
  return s;
}

/// ASCII OBJ, 1-based: one "v" line per vertex, then one "f" line per face.
inline std::string obj_text(const std::vector<Vertex>& vertices, const std::vector<Face>& faces) {
  std::string s;
  for (const Vertex& v : vertices) s += vertex_line("v ", v);
  for (const Face& f : faces) {
    s += "f";
    for (int i : f) (s += ' ') += std::to_string(i + 1);
    s += '\n';
  }
  return s;
}

/// The cube OFF with triangles: lines 3-10 are the vertices, lines 11-22 the triangles.
inline std::string cube_off() { return off_text(cube_vertices(), cube_triangles()); }
/// The cube OFF with quads: lines 3-10 are the vertices, lines 11-16 the quads.
inline std::string cube_quads_off() { return off_text(cube_vertices(), cube_quads()); }
/// The cube OBJ with quads: lines 1-8 are the vertices, lines 9-14 the quads.
inline std::string cube_obj() { return obj_text(cube_vertices(), cube_quads()); }

/// Replaces line `number` (1-based) of `text` by `line` (given without its newline).
inline std::string replace_line(const std::string& text, int number, const std::string& line) {
  std::size_t start = 0;
  for (int i = 1; i < number; ++i) start = text.find('\n', start) + 1;
  const std::size_t end = text.find('\n', start);
  return text.substr(0, start) + line + text.substr(end);
}

/// The first `count` lines of `text`.
inline std::string first_lines(const std::string& text, int count) {
  std::size_t end = 0;
  for (int i = 0; i < count; ++i) end = text.find('\n', end) + 1;
  return text.substr(0, end);
}

/// PLY header of 10 lines; `length_type` is the type of the face list lengths.
inline std::string ply_header(const std::string& format, std::size_t vertices, std::size_t faces,
                              const std::string& length_type = "uchar") {
  return "ply\nformat " + format + " 1.0\ncomment written by hvsa tests\nelement vertex " +
         std::to_string(vertices) +
         "\nproperty float x\nproperty float y\nproperty float z\nelement face " +
         std::to_string(faces) + "\nproperty list " + length_type +
         " int vertex_indices\nend_header\n";
}

/// ASCII PLY (header of 10 lines, then one line per vertex and per face).
inline std::string ply_ascii(const std::vector<Vertex>& vertices, const std::vector<Face>& faces,
                             const std::string& length_type = "uchar") {
  std::string s = ply_header("ascii", vertices.size(), faces.size(), length_type);
  for (const Vertex& v : vertices) s += vertex_line("", v);
  for (const Face& f : faces) {
    s += std::to_string(f.size());
    for (int i : f) (s += ' ') += std::to_string(i);
    s += '\n';
  }
  return s;
}

// ---------------------------------------------------------------------------
// Binary writers (explicit byte order, whatever the host's).

inline void put_u32(std::string& s, std::uint32_t v, bool big_endian = false) {
  for (int i = 0; i < 4; ++i) {
    const int shift = big_endian ? 8 * (3 - i) : 8 * i;
    s += static_cast<char>((v >> shift) & 0xFFu);
  }
}
inline void put_f32(std::string& s, float f, bool big_endian = false) {
  put_u32(s, std::bit_cast<std::uint32_t>(f), big_endian);
}

/// Binary PLY, float coordinates, faces as "list uchar int vertex_indices"
/// (or "list uint int" with `uint_lengths`).
inline std::string ply_binary(const std::vector<Vertex>& vertices, const std::vector<Face>& faces,
                              bool big_endian = false, bool uint_lengths = false) {
  std::string s = ply_header(big_endian ? "binary_big_endian" : "binary_little_endian",
                             vertices.size(), faces.size(), uint_lengths ? "uint" : "uchar");
  for (const Vertex& v : vertices)
    for (float c : v) put_f32(s, c, big_endian);
  for (const Face& f : faces) {
    if (uint_lengths)
      put_u32(s, static_cast<std::uint32_t>(f.size()), big_endian);
    else
      s += static_cast<char>(f.size());
    for (int i : f) put_u32(s, static_cast<std::uint32_t>(i), big_endian);
  }
  return s;
}

/// Binary STL: 80-byte header (starting with `header_text`), triangle count
/// (`announced`, or the real count when negative), 50 bytes per triangle.
inline std::string stl_binary(const std::vector<std::array<Vertex, 3>>& triangles,
                              const std::string& header_text = "binary STL written by hvsa tests",
                              long long announced = -1) {
  std::string s = header_text.substr(0, 80);
  s.resize(80, '\0');
  put_u32(s, static_cast<std::uint32_t>(announced < 0 ? static_cast<long long>(triangles.size())
                                                      : announced));
  for (const auto& t : triangles) {
    for (int i = 0; i < 3; ++i) put_f32(s, 0.0f);  // normal: ignored by readers
    for (const Vertex& v : t)
      for (float c : v) put_f32(s, c);
    s += std::string(2, '\0');  // attribute byte count
  }
  return s;
}

inline std::string stl_ascii(const std::vector<std::array<Vertex, 3>>& triangles) {
  std::string s = "solid cube\n";
  for (const auto& t : triangles) {
    s += "  facet normal 0 0 0\n    outer loop\n";
    for (const Vertex& v : t) s += vertex_line("      vertex ", v);
    s += "    endloop\n  endfacet\n";
  }
  return s + "endsolid cube\n";
}

// ---------------------------------------------------------------------------
// The catalogue of bad files.

/// A file read_mesh must reject with an InputError whose message starts with
/// the path (followed by ":LINE" when `line` > 0) and contains `expected_phrase`.
struct BadInput {
  std::string name;             ///< identifier (letters, digits, underscores)
  std::string file_name;        ///< file name to write `content` to (the extension matters)
  std::string content;          ///< the bytes of the file
  std::string expected_phrase;  ///< part of the error message
  int line = 0;                 ///< line number the message must give, 0 for none
};

inline std::vector<BadInput> bad_inputs() {
  const std::string off = cube_off(), obj = cube_obj();
  const std::string one_triangle_ply_head =
      "ply\nformat ascii 1.0\nelement vertex 3\nproperty float x\nproperty float y\n"
      "property float z\nelement face 1\nproperty list uchar int vertex_indices\nend_header\n";
  const std::string one_triangle_ply_data = "0 0 0\n1 0 0\n0 1 0\n3 0 1 2\n";

  std::vector<Vertex> nan_vertices = cube_vertices();
  nan_vertices[2][1] = std::bit_cast<float>(0x7FC00000u);  // quiet NaN
  const std::string uint_lists = ply_binary(cube_vertices(), cube_quads(), false, true);
  std::string huge_list_binary = uint_lists;
  const std::size_t first_face = uint_lists.find("end_header\n") + 11 + 8 * 12;
  huge_list_binary.replace(first_face, 4, std::string("\x00\x28\x6b\xee", 4));  // 4e9
  auto nan_soup = cube_soup();
  nan_soup[0][1][0] = std::bit_cast<float>(0x7FC00000u);

  std::vector<BadInput> c = {
      // Any format.
      {"unknown_extension", "cube.xyz", off, "unknown extension '.xyz'"},
      {"no_extension", "cube", off, "no file extension"},
      {"empty_off", "empty.off", "", "file is empty"},
      {"empty_stl", "empty.stl", "", "file is empty"},

      // OFF.
      {"off_truncated_vertices", "truncated.off", first_lines(off, 7),
       "file ends after 5 of 8 vertices (truncated)"},
      {"off_truncated_faces", "truncated_faces.off", first_lines(off, 16),
       "file ends after 6 of 12 faces (truncated)"},
      {"off_garbled_coordinate", "garbled.off", replace_line(off, 5, "1 abc 0"),
       "expected 3 coordinates, got 'abc'", 5},
      {"off_missing_coordinate", "short_vertex.off", replace_line(off, 6, "0 1"),
       "expected 3 coordinates, got '0 1'", 6},
      {"off_nan", "nan.off", replace_line(off, 7, "nan 0 1"), "non-finite coordinate 'nan'", 7},
      {"off_inf", "inf.off", replace_line(off, 8, "1 inf 1"), "non-finite coordinate 'inf'", 8},
      {"off_overflow", "overflow.off", replace_line(off, 9, "1 1 1e999"),
       "non-finite coordinate '1e999'", 9},
      {"off_index_out_of_range", "index.off", replace_line(off, 14, "3 0 57 2"),
       "face index 57 out of range (file has 8 vertices)", 14},
      {"off_negative_index", "negative_index.off", replace_line(off, 15, "3 0 -1 2"),
       "face index -1 out of range (file has 8 vertices)", 15},
      {"off_two_vertex_face", "two_vertex_face.off", replace_line(off, 12, "2 0 1"),
       "face 1 has only 2 vertices", 12},
      {"off_face_missing_index", "missing_index.off", replace_line(off, 13, "3 0 1"),
       "face 2 lists 2 of 3 vertex indices", 13},
      {"off_garbled_index", "garbled_index.off", replace_line(off, 16, "3 0 x 2"),
       "expected a vertex index, got 'x'", 16},
      {"off_huge_polygon", "huge_polygon.off", replace_line(off, 11, "99999999999 0 3 2"),
       "face 0 lists 3 of 99999999999 vertex indices", 11},
      {"off_no_faces", "no_faces.off", off_text(cube_vertices(), {}), "mesh has no faces"},
      {"off_bad_keyword", "keyword.off", replace_line(off, 1, "OFX"),
       "expected an OFF header, got 'OFX'", 1},
      {"off_two_counts", "two_counts.off", replace_line(off, 2, "8 12"),
       "expected 3 counts (vertices faces edges), got '8 12'", 2},
      {"off_huge_edge_count", "huge_edge_count.off", replace_line(off, 2, "8 12 -2147483648"),
       "bad edge count '-2147483648'", 2},
      {"off_negative_count", "negative_count.off", replace_line(off, 2, "-8 12 0"),
       "bad vertex count '-8'", 2},
      {"off_huge_counts", "huge_counts.off", "OFF\n2000000000 2000000000 0\n0 0 0\n",
       "file ends after 1 of 2000000000 vertices (truncated)"},
      {"off_more_faces_than_declared", "more_faces.off", off + "3 0 1 2\n",
       "unexpected '3 0 1 2' after the 12 faces the header declares", 23},
      {"off_fractional_index", "fractional_index.off", replace_line(off, 16, "3 0 3.7 2"),
       "expected a vertex index, got '3.7'", 16},
      {"off_homogeneous_zero_w", "zero_w.off", "4OFF\n3 1 0\n0 0 0 0\n1 0 0 1\n0 1 0 1\n3 0 1 2\n",
       "homogeneous coordinate w is 0", 3},

      // OBJ (cube: vertices on lines 1-8, quads on lines 9-14).
      {"obj_index_out_of_range", "index.obj", replace_line(obj, 11, "f 1 2 57 4"),
       "face index 57 out of range (file has 8 vertices)", 11},
      {"obj_index_one_past_the_end", "index_n_plus_1.obj", replace_line(obj, 12, "f 1 2 9 4"),
       "face index 9 out of range (file has 8 vertices)", 12},
      {"obj_index_zero", "index_zero.obj", replace_line(obj, 9, "f 0 1 2"),
       "face index 0 out of range", 9},
      {"obj_relative_index_before_first_vertex", "relative.obj",
       replace_line(obj, 10, "f -1 -2 -9"),
       "face index -9 out of range (8 vertices before this line)", 10},
      {"obj_garbled_coordinate", "garbled.obj", replace_line(obj, 3, "v 0 abc 0"),
       "expected 3 coordinates, got 'abc'", 3},
      {"obj_nan", "nan.obj", replace_line(obj, 4, "v 0 nan 0"), "non-finite coordinate 'nan'", 4},
      {"obj_inf", "inf.obj", replace_line(obj, 5, "v -inf 0 0"), "non-finite coordinate '-inf'", 5},
      {"obj_garbled_index", "garbled_index.obj", replace_line(obj, 13, "f 1 2 abc"),
       "expected a vertex index, got 'abc'", 13},
      {"obj_two_vertex_face", "two_vertex_face.obj", replace_line(obj, 14, "f 1 2"),
       "face 5 has only 2 vertices", 14},
      {"obj_unsupported_statement", "statement.obj", replace_line(obj, 9, "xyz 1 2 3"),
       "unsupported OBJ statement 'xyz'", 9},
      {"obj_no_faces", "no_faces.obj", obj_text(cube_vertices(), {}), "mesh has no faces"},

      // PLY.
      {"ply_garbled_header", "garbled_header.ply",
       replace_line(ply_ascii(cube_vertices(), cube_quads()), 4, "element vertex three"),
       "garbled PLY header line 'element vertex three'", 4},
      {"ply_not_ply", "not_ply.ply", "plx\nformat ascii 1.0\nend_header\n", "not a PLY file", 1},
      {"ply_unknown_format", "format.ply", "ply\nformat asciii 1.0\nend_header\n",
       "unknown PLY format 'asciii'", 2},
      {"ply_no_end_header", "no_end_header.ply",
       "ply\nformat ascii 1.0\nelement vertex 3\nproperty float x\n", "no end_header line"},
      {"ply_property_before_element", "property_first.ply",
       "ply\nformat ascii 1.0\nproperty float x\nelement vertex 3\nend_header\n",
       "garbled PLY header line 'property float x'", 3},
      {"ply_integer_coordinates", "int_x.ply",
       replace_line(one_triangle_ply_head, 4, "property int x") + one_triangle_ply_data,
       "PLY vertex property 'x' has type int (expected float or double)", 4},
      {"ply_unknown_property_type", "unknown_type.ply",
       replace_line(one_triangle_ply_head, 5, "property float32x y") + one_triangle_ply_data,
       "unknown PLY property type 'float32x'", 5},
      {"ply_missing_z", "missing_z.ply",
       replace_line(one_triangle_ply_head, 6, "comment no z") + "0 0\n1 0\n0 1\n3 0 1 2\n",
       "PLY vertex element has no property 'z'", 3},
      {"ply_short_indices", "short_indices.ply",
       replace_line(one_triangle_ply_head, 8, "property list uchar ushort vertex_indices") +
           one_triangle_ply_data,
       "must be a list of int or uint", 8},
      {"ply_huge_element", "huge_element.ply",
       "ply\nformat ascii 1.0\nelement junk 1000000000000\nend_header\n", "(truncated)", 3},
      {"ply_huge_list_ascii", "huge_list_ascii.ply",
       replace_line(ply_ascii(cube_vertices(), cube_quads(), "int"), 22, "4000000000 2 3 7 6"),
       "PLY list length '4000000000' in face 3 runs past the end of the file", 22},
      {"ply_huge_list_binary", "huge_list_binary.ply", huge_list_binary,
       "PLY list length 4000000000 in face 0 runs past the end of the file"},
      {"ply_truncated_binary_lists", "truncated_lists.ply",
       uint_lists.substr(0, uint_lists.size() - 10),
       "PLY list length 4 in face 5 runs past the end of the file"},
      {"ply_truncated_ascii_lists", "truncated_ascii_lists.ply",
       first_lines(ply_ascii(cube_vertices(), cube_quads(), "int"), 21) + "4 2 3",
       "PLY list length '4' in face 3 runs past the end of the file", 22},
      {"ply_truncated_ascii_vertices", "truncated_ascii_vertices.ply",
       first_lines(ply_ascii(cube_vertices(), cube_quads(), "int"), 14) + "0 1",
       "PLY data ends inside vertex 4 (truncated)"},
      {"ply_truncated_data", "truncated.ply", one_triangle_ply_head + "0 0 0\n1 0 0\n",
       "PLY data ends inside vertex 2 (truncated)"},
      {"ply_ascii_nan", "nan_ascii.ply", one_triangle_ply_head + "0 0 0\n1 nan 0\n0 1 0\n3 0 1 2\n",
       "non-finite coordinate 'nan' in vertex 1", 11},
      {"ply_ascii_garbled_number", "garbled_ascii.ply", one_triangle_ply_head + "0 0 0\n1 0 0\n0 1x 0\n3 0 1 2\n",
       "expected a number for vertex 2 property 'y', got '1x'", 12},
      {"ply_ascii_fractional_index", "fractional_ascii.ply",
       one_triangle_ply_head + "0 0 0\n1 0 0\n0 1 0\n3 0 1.5 2\n",
       "expected an integer (int) for face 0 property 'vertex_indices', got '1.5'", 13},
      {"ply_ascii_float_overflow", "overflow_ascii.ply", one_triangle_ply_head + "0 0 0\n1e200 0 0\n0 1 0\n3 0 1 2\n",
       "value '1e200' of vertex 1 property 'x' does not fit its type float", 11},
      {"ply_more_items_than_declared", "more_items.ply",
       one_triangle_ply_head + one_triangle_ply_data + "3 0 2 1\n",
       "unexpected '3' after the last item the PLY header declares", 14},
      {"ply_binary_trailing_bytes", "trailing.ply", ply_binary(cube_vertices(), cube_quads()) + "junk",
       "4 bytes after the last item the PLY header declares"},
      {"ply_index_out_of_range", "index.ply",
       one_triangle_ply_head + "0 0 0\n1 0 0\n0 1 0\n3 0 1 9\n",
       "face index 9 out of range in face 0 (file has 3 vertices)", 13},
      {"ply_index_negative", "negative_index.ply",
       one_triangle_ply_head + "0 0 0\n1 0 0\n0 1 0\n3 0 -1 2\n",
       "face index -1 out of range in face 0 (file has 3 vertices)", 13},
      {"ply_binary_index_out_of_range", "index_binary.ply",
       ply_binary(cube_vertices(), {{0, 1, 2, 99}}),
       "face index 99 out of range in face 0 (file has 8 vertices)"},
      {"ply_binary_nan", "nan_binary.ply", ply_binary(nan_vertices, cube_quads()),
       "non-finite coordinate nan in vertex 2"},

      // STL.
      {"stl_binary_truncated", "truncated.stl", stl_binary(cube_soup()).substr(0, 84 + 3 * 50),
       "binary STL header announces 12 triangles but the file holds data for 3 (truncated)"},
      {"stl_binary_trailing_bytes", "trailing.stl", stl_binary(cube_soup()) + std::string(7, '\1'),
       "7 bytes after the 12 triangles the binary STL header announces"},
      {"stl_binary_too_short", "short.stl", std::string(40, '\0'),
       "file is too short for a binary STL"},
      {"stl_binary_nan", "nan.stl", stl_binary(nan_soup),
       "non-finite coordinate nan in triangle 0"},
      {"stl_ascii_truncated_short", "truncated_short.stl",
       "solid t\nfacet normal 0 0 1\nouter loop\nvertex 0 0 0\n", "has no 'endsolid' line"},
      {"stl_ascii_truncated", "truncated_ascii.stl", stl_ascii(cube_soup()).substr(0, 400),
       "has no 'endsolid' line"},
      {"stl_ascii_garbled", "garbled_ascii.stl",
       "solid t\nfacet normal 0 0 1\nouter loop\nvertex 0 abc 0\nvertex 1 0 0\nvertex 0 1 0\n"
       "endloop\nendfacet\nendsolid t\n",
       "expected 3 coordinates, got 'abc'", 4},
      {"stl_ascii_nan", "nan_ascii.stl",
       "solid t\nfacet normal 0 0 1\nouter loop\nvertex 0 0 0\nvertex 1 nan 0\nvertex 0 1 0\n"
       "endloop\nendfacet\nendsolid t\n",
       "non-finite coordinate 'nan'", 5},
      {"stl_ascii_four_vertices", "four_vertices.stl",
       "solid t\nfacet normal 0 0 1\nouter loop\nvertex 0 0 0\nvertex 1 0 0\nvertex 0 1 0\n"
       "vertex 1 1 0\nendloop\nendfacet\nendsolid t\n",
       "facet has 4 vertices (an STL facet has 3)", 8},
  };
  return c;
}

}  // namespace hvsa::test
