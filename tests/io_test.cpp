// read_mesh: every format on a cube, triangulation and source faces, welding
// and orientation, the catalogue of bad inputs, awkward but valid meshes, and
// mutated files that must give either a sane mesh or an InputError.
#include "hvsa/io.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <filesystem>
#include <limits>
#include <fstream>
#include <unistd.h>
#include <map>
#include <random>
#include <string>
#include <utility>
#include <vector>

#include "hvsa/errors.h"
#include "hvsa/mesh.h"
#include "support/bad_inputs.h"

namespace hvsa::test {
// Lets GoogleTest name a catalogue entry instead of dumping its bytes.
void PrintTo(const BadInput& bad, std::ostream* os) { *os << bad.name; }
}  // namespace hvsa::test

namespace fs = std::filesystem;
using namespace hvsa::test;

namespace {

const TempDir& temp() {
  static const TempDir dir("hvsa_io_test");
  return dir;
}

std::string write(const std::string& name, const std::string& bytes) {
  return temp().write(name, bytes);
}

double signed_volume(const hvsa::Mesh& m) {
  double v = 0;
  for (const auto& t : m.triangles)
    v += m.positions[t[0]].dot(m.positions[t[1]].cross(m.positions[t[2]])) / 6;
  return v;
}

/// Every undirected edge is used exactly once in each direction.
bool closed_and_consistent(const hvsa::Mesh& m) {
  std::map<std::pair<int, int>, int> uses;
  for (const auto& t : m.triangles)
    for (int k = 0; k < 3; ++k) ++uses[{t[k], t[(k + 1) % 3]}];
  for (const auto& [edge, count] : uses) {
    const auto back = uses.find({edge.second, edge.first});
    if (count != 1 || back == uses.end() || back->second != 1) return false;
  }
  return true;
}

/// No directed edge is used twice (consistent orientation, boundaries allowed).
bool consistently_oriented(const hvsa::Mesh& m) {
  std::map<std::pair<int, int>, int> uses;
  for (const auto& t : m.triangles)
    for (int k = 0; k < 3; ++k)
      if (++uses[{t[k], t[(k + 1) % 3]}] > 1) return false;
  return true;
}

/// What every mesh read_mesh returns must satisfy.
void expect_sane(const hvsa::Mesh& m) {
  ASSERT_GT(m.num_faces(), 0u);
  for (const auto& p : m.positions) ASSERT_TRUE(p.allFinite());
  for (const auto& t : m.triangles)
    for (int i : t) ASSERT_TRUE(i >= 0 && std::size_t(i) < m.num_vertices());
  ASSERT_GE(m.num_input_faces(), 1u);
  if (m.source_face.empty()) {
    ASSERT_EQ(m.num_input_faces(), m.num_faces());
  } else {
    ASSERT_EQ(m.source_face.size(), m.num_faces());
    ASSERT_TRUE(std::is_sorted(m.source_face.begin(), m.source_face.end()));
    ASSERT_EQ(m.source_face.front(), 0);
    ASSERT_EQ(std::size_t(m.source_face.back()) + 1, m.num_input_faces());
  }
}

void expect_outward_cube(const hvsa::Mesh& m) {
  expect_sane(m);
  EXPECT_EQ(m.num_vertices(), 8u);
  EXPECT_EQ(m.num_faces(), 12u);
  EXPECT_TRUE(closed_and_consistent(m));
  EXPECT_NEAR(signed_volume(m), 1.0, 1e-12);
}

/// The message of the InputError read_mesh throws (fails the test otherwise).
std::string error_of(const std::string& path) {
  try {
    hvsa::read_mesh(path);
  } catch (const hvsa::InputError& e) {
    const std::string message = e.what();
    EXPECT_EQ(message.find('\n'), std::string::npos) << "one line: " << message;
    EXPECT_EQ(message.rfind(path + ":", 0), 0u) << "starts with the path: " << message;
    return message;
  } catch (const std::exception& e) {
    ADD_FAILURE() << path << ": not an InputError: " << e.what();
    return "";
  }
  ADD_FAILURE() << path << ": read without error";
  return "";
}

std::vector<Face> reversed(std::vector<Face> faces) {
  for (Face& f : faces) std::reverse(f.begin(), f.end());
  return faces;
}

// ---------------------------------------------------------------------------
// Every format on the cube.

TEST(ReadMesh, OffTriangles) {
  const hvsa::Mesh m = hvsa::read_mesh(write("cube.off", cube_off()));
  expect_outward_cube(m);
  EXPECT_TRUE(m.source_face.empty()) << "identity when every face is a triangle";
  EXPECT_EQ(m.num_input_faces(), 12u);
  EXPECT_EQ(m.positions[6], Eigen::Vector3d(1, 1, 1));
  EXPECT_EQ(m.triangles[0], (std::array<int, 3>{0, 3, 2})) << "input order and orientation kept";
}

TEST(ReadMesh, OffQuadsAreTriangulatedWithTheirSourceFace) {
  const hvsa::Mesh m = hvsa::read_mesh(write("cube_quads.off", cube_quads_off()));
  expect_outward_cube(m);
  EXPECT_EQ(m.input_face_count, 6u);
  ASSERT_EQ(m.source_face.size(), 12u);
  for (int t = 0; t < 12; ++t) EXPECT_EQ(m.source_face[t], t / 2) << t;
  // Both triangles of a quad lie in its plane: the unit normal of each triangle
  // is the same axis for the two halves.
  for (int t = 0; t < 12; t += 2) {
    const auto n = [&](int i) {
      const auto& tr = m.triangles[i];
      return (m.positions[tr[1]] - m.positions[tr[0]])
          .cross(m.positions[tr[2]] - m.positions[tr[0]])
          .normalized()
          .eval();
    };
    EXPECT_NEAR((n(t) - n(t + 1)).norm(), 0.0, 1e-12) << t;
  }
}

TEST(ReadMesh, ObjOneBased) {
  const hvsa::Mesh m = hvsa::read_mesh(write("cube.obj", cube_obj()));
  expect_outward_cube(m);
  EXPECT_EQ(m.input_face_count, 6u);
  EXPECT_EQ(m.positions[1], Eigen::Vector3d(1, 0, 0));
}

TEST(ReadMesh, ObjWithTexturesNormalsGroupsAndPolylines) {
  std::string s = "# cube with everything an exporter writes\nmtllib cube.mtl\no cube\n";
  for (const Vertex& v : cube_vertices()) s += vertex_line("v ", v);
  s += "vt 0 0\nvt 1 0\nvt 1 1\nvt 0 1\nvn 0 0 1\ng sides\nusemtl grey\ns off\n";
  const auto& q = cube_quads();
  const auto idx = [](int i) { return std::to_string(i + 1); };
  for (int f = 0; f < 3; ++f)  // v/vt/vn
    s += "f " + idx(q[f][0]) + "/1/1 " + idx(q[f][1]) + "/2/1 " + idx(q[f][2]) + "/3/1 " +
         idx(q[f][3]) + "/4/1\n";
  s += "f\t" + idx(q[3][0]) + "//1\t" + idx(q[3][1]) + "//1\t" + idx(q[3][2]) + "//1\t" +
       idx(q[3][3]) + "//1\n";  // v//vn, tab separated
  s += "l 1 2\n";               // a polyline: ignored
  for (int f = 4; f < 6; ++f)   // v/vt
    s += "f " + idx(q[f][0]) + "/1 " + idx(q[f][1]) + "/2 " + idx(q[f][2]) + "/3 " + idx(q[f][3]) +
         "/4 # comment\n";
  const hvsa::Mesh m = hvsa::read_mesh(write("cube_tokens.obj", s));
  expect_outward_cube(m);
  EXPECT_EQ(m.input_face_count, 6u);
}

TEST(ReadMesh, ObjRelativeIndices) {
  std::string s;
  for (const Vertex& v : cube_vertices()) s += vertex_line("v ", v);
  for (const Face& f : cube_quads()) {
    s += "f";
    for (int i : f) (s += ' ') += std::to_string(i - 8);
    s += "\n";
  }
  expect_outward_cube(hvsa::read_mesh(write("cube_relative.obj", s)));
}

TEST(ReadMesh, PlyAscii) {
  const hvsa::Mesh m = hvsa::read_mesh(write("cube.ply", ply_ascii(cube_vertices(), cube_quads())));
  expect_outward_cube(m);
  EXPECT_EQ(m.input_face_count, 6u);
}

TEST(ReadMesh, PlyBinaryLittleEndian) {
  const std::string bytes = ply_binary(cube_vertices(), cube_quads());
  const hvsa::Mesh m = hvsa::read_mesh(write("cube_le.ply", bytes));
  expect_outward_cube(m);
  EXPECT_EQ(m.input_face_count, 6u);
  EXPECT_EQ(m.positions[5], Eigen::Vector3d(1, 0, 1));
}

TEST(ReadMesh, PlyBinaryBigEndian) {
  const std::string bytes = ply_binary(cube_vertices(), cube_quads(), true);
  expect_outward_cube(hvsa::read_mesh(write("cube_be.ply", bytes)));
}

TEST(ReadMesh, PlyWith32BitListLengths) {
  expect_outward_cube(hvsa::read_mesh(
      write("cube_uint_lengths.ply", ply_binary(cube_vertices(), cube_quads(), false, true))));
  expect_outward_cube(hvsa::read_mesh(
      write("cube_uint_lengths_be.ply", ply_binary(cube_vertices(), cube_quads(), true, true))));
  expect_outward_cube(hvsa::read_mesh(
      write("cube_int_lengths.ply", ply_ascii(cube_vertices(), cube_quads(), "int"))));
}

TEST(ReadMesh, PlyWithColoursAndExtraElements) {
  std::string s =
      "ply\nformat ascii 1.0\nobj_info made by hand\nelement vertex 8\nproperty double x\n"
      "property double y\nproperty double z\nproperty uchar red\nproperty uchar green\n"
      "property uchar blue\nelement face 6\nproperty list uchar uint vertex_index\n"
      "property uchar red\nproperty uchar green\nproperty uchar blue\nelement extra 1\n"
      "property float value\nend_header\n";
  for (const Vertex& v : cube_vertices()) s += vertex_line("", v).substr(0, 5) + " 10 20 30\n";
  for (const Face& f : cube_quads())
    s += "4 " + std::to_string(f[0]) + " " + std::to_string(f[1]) + " " + std::to_string(f[2]) +
         " " + std::to_string(f[3]) + " 255 0 0\n";
  s += "3.5\n";
  expect_outward_cube(hvsa::read_mesh(write("cube_colours.ply", s)));
}

TEST(ReadMesh, StlAsciiIsWelded) {
  const hvsa::Mesh m = hvsa::read_mesh(write("cube_ascii.stl", stl_ascii(cube_soup())));
  expect_outward_cube(m);  // 36 soup points -> 8 vertices
  EXPECT_TRUE(m.source_face.empty());
}

TEST(ReadMesh, StlBinaryIsWelded) {
  expect_outward_cube(hvsa::read_mesh(write("cube_binary.stl", stl_binary(cube_soup()))));
}

TEST(ReadMesh, StlBinaryWhoseHeaderSaysSolid) {
  // Many exporters start the 80-byte header of a binary STL with "solid".
  const std::string bytes = stl_binary(cube_soup(), "solid cube exported as binary");
  expect_outward_cube(hvsa::read_mesh(write("cube_solid_header.stl", bytes)));
}

TEST(ReadMesh, ExtensionIsCaseInsensitive) {
  expect_outward_cube(hvsa::read_mesh(write("CUBE.OFF", cube_off())));
  expect_outward_cube(hvsa::read_mesh(write("Cube.Stl", stl_binary(cube_soup()))));
}

TEST(ReadMesh, OffWithCommentsBlankLinesAndCrlf) {
  std::string s = cube_off();
  s = replace_line(s, 1, "OFF # keyword");
  s = replace_line(s, 3, "\n# a comment line\n0 0 0 # first vertex");
  std::string crlf;
  for (char c : s) crlf += c == '\n' ? std::string("\r\n") : std::string(1, c);
  expect_outward_cube(hvsa::read_mesh(write("cube_comments.off", crlf)));
}

// ---------------------------------------------------------------------------
// Triangulation.

TEST(ReadMesh, MixedPolygonsKeepTheirSourceFace) {
  // Three separate polygons in the plane z = 0, counter-clockwise.
  const std::vector<Vertex> v = {{0, 0, 0}, {1, 0, 0},    {0, 1, 0},    {2, 0, 0},
                                 {3, 0, 0}, {3, 1, 0},    {2, 1, 0},    {4, 0, 0},
                                 {5, 0, 0}, {5.5f, 1, 0}, {4.5f, 2, 0}, {3.5f, 1, 0}};
  const std::vector<Face> f = {{0, 1, 2}, {3, 4, 5, 6}, {7, 8, 9, 10, 11}};
  const hvsa::Mesh m = hvsa::read_mesh(write("mixed.off", off_text(v, f)));
  expect_sane(m);
  EXPECT_EQ(m.num_faces(), 6u);
  EXPECT_EQ(m.input_face_count, 3u);
  EXPECT_EQ(m.source_face, (std::vector<int>{0, 1, 1, 2, 2, 2}));
  double area = 0;
  for (const auto& t : m.triangles) {
    const double a =
        (m.positions[t[1]] - m.positions[t[0]]).cross(m.positions[t[2]] - m.positions[t[0]]).z() /
        2;
    EXPECT_GE(a, 0.0);
    area += a;
  }
  EXPECT_NEAR(area, 0.5 + 1 + 2.5, 1e-6);
}

TEST(ReadMesh, ConvexQuadIsCutAlongItsShorterDiagonal) {
  // Rhombus: diagonal 0-2 has length 4, diagonal 1-3 length 2.
  const std::vector<Vertex> v = {{-2, 0, 0}, {0, -1, 0}, {2, 0, 0}, {0, 1, 0}};
  const hvsa::Mesh m = hvsa::read_mesh(write("rhombus.off", off_text(v, {{0, 1, 2, 3}})));
  ASSERT_EQ(m.num_faces(), 2u);
  for (const auto& t : m.triangles) {
    EXPECT_NE(std::find(t.begin(), t.end(), 1), t.end());
    EXPECT_NE(std::find(t.begin(), t.end(), 3), t.end());
  }
}

TEST(ReadMesh, NonConvexQuadIsCutAlongItsInnerDiagonal) {
  // Dart with the reflex vertex 3: the shorter diagonal 0-2 lies outside.
  const std::vector<Vertex> v = {{-1, 0, 0}, {0, -3, 0}, {1, 0, 0}, {0, -0.5f, 0}};
  const hvsa::Mesh m = hvsa::read_mesh(write("dart.off", off_text(v, {{0, 1, 2, 3}})));
  ASSERT_EQ(m.num_faces(), 2u);
  double area = 0;
  for (const auto& t : m.triangles) {
    const double a =
        (m.positions[t[1]] - m.positions[t[0]]).cross(m.positions[t[2]] - m.positions[t[0]]).z() /
        2;
    EXPECT_GT(a, 0.0) << "no folded triangle";
    area += a;
  }
  EXPECT_NEAR(area, 2.5, 1e-6);
}

// ---------------------------------------------------------------------------
// Welding and orientation.

TEST(ReadMesh, DuplicatePointsAreWeldedInEveryFormat) {
  std::vector<Vertex> v;
  std::vector<Face> f;
  for (const auto& t : cube_soup()) {
    f.push_back({int(v.size()), int(v.size()) + 1, int(v.size()) + 2});
    v.insert(v.end(), t.begin(), t.end());
  }
  expect_outward_cube(hvsa::read_mesh(write("soup.off", off_text(v, f))));
  expect_outward_cube(hvsa::read_mesh(write("soup.obj", obj_text(v, f))));
  expect_outward_cube(hvsa::read_mesh(write("soup.ply", ply_binary(v, f))));
}

TEST(ReadMesh, OutwardOrientationIsKept) {
  for (const char* name : {"kept.off", "kept.stl"}) {
    const std::string bytes =
        std::string(name).ends_with(".off") ? cube_off() : stl_binary(cube_soup());
    const hvsa::Mesh m = hvsa::read_mesh(write(name, bytes));
    EXPECT_GT(signed_volume(m), 0) << name;
  }
}

TEST(ReadMesh, InwardCubeStaysInward) {
  // read_mesh makes orientations consistent; it does not decide what is outside.
  const hvsa::Mesh m =
      hvsa::read_mesh(write("inward.off", off_text(cube_vertices(), reversed(cube_triangles()))));
  EXPECT_TRUE(closed_and_consistent(m));
  EXPECT_NEAR(signed_volume(m), -1.0, 1e-12);
}

TEST(ReadMesh, AFlippedFaceIsTurnedBackWhateverItsPosition) {
  // CGAL keeps the first face of a component and propagates: a flipped first
  // face would turn the whole cube inside out without the majority rule.
  for (int flipped_face : {0, 5, 11}) {
    auto faces = cube_triangles();
    std::reverse(faces[flipped_face].begin(), faces[flipped_face].end());
    const std::string name = "flipped_" + std::to_string(flipped_face) + ".off";
    const hvsa::Mesh m = hvsa::read_mesh(write(name, off_text(cube_vertices(), faces)));
    expect_outward_cube(m);
    const Face expected = cube_triangles()[flipped_face];
    const auto& got = m.triangles[flipped_face];
    bool same_cycle = false;  // the outward orientation, starting anywhere
    for (int r = 0; r < 3; ++r)
      same_cycle |= got[0] == expected[r] && got[1] == expected[(r + 1) % 3] &&
                    got[2] == expected[(r + 2) % 3];
    EXPECT_TRUE(same_cycle) << flipped_face;
  }
}

TEST(ReadMesh, QuadsAreOrientedBeforeTriangulation) {
  auto quads = cube_quads();
  std::reverse(quads[0].begin(), quads[0].end());
  std::reverse(quads[3].begin(), quads[3].end());
  const hvsa::Mesh m =
      hvsa::read_mesh(write("flipped_quads.obj", obj_text(cube_vertices(), quads)));
  expect_outward_cube(m);
  EXPECT_EQ(m.source_face, (std::vector<int>{0, 0, 1, 1, 2, 2, 3, 3, 4, 4, 5, 5}));
}

// ---------------------------------------------------------------------------
// Awkward but valid meshes: read as they are, nothing removed.

TEST(ReadMesh, ZeroAreaFaceIsKept) {
  auto v = cube_vertices();
  v.push_back({0.5f, 0, 0});  // on the edge 0-1
  auto f = cube_triangles();
  f.push_back({0, 8, 1});  // collinear
  f.push_back({0, 0, 1});  // repeated vertex
  const hvsa::Mesh m = hvsa::read_mesh(write("zero_area.off", off_text(v, f)));
  expect_sane(m);
  EXPECT_EQ(m.num_faces(), 14u);
  EXPECT_EQ(m.num_vertices(), 9u);
  EXPECT_EQ(m.triangles[13], (std::array<int, 3>{0, 0, 1}));
}

TEST(ReadMesh, FaceDegenerateOnlyAfterWeldingIsKept) {
  auto v = cube_vertices();
  v.push_back(v[0]);  // vertex 8 is a copy of vertex 0
  auto f = cube_triangles();
  f.push_back({0, 8, 1});
  f.push_back({8, 1, 0, 3});  // a quad that collapses to a triangle
  const hvsa::Mesh m = hvsa::read_mesh(write("weld_degenerate.off", off_text(v, f)));
  expect_sane(m);
  EXPECT_EQ(m.num_vertices(), 8u);
  EXPECT_EQ(m.num_faces(), 15u);
  EXPECT_EQ(m.input_face_count, 14u);
  EXPECT_EQ(m.triangles[12], (std::array<int, 3>{0, 0, 1}));
}

TEST(ReadMesh, NonManifoldEdgeIsKept) {
  const std::vector<Vertex> v = {{0, 0, 0}, {1, 0, 0}, {0, 1, 0}, {0, -1, 0}, {0, 0, 1}};
  const std::vector<Face> f = {{0, 1, 2}, {1, 0, 3}, {0, 1, 4}};  // three faces on edge 0-1
  const hvsa::Mesh m = hvsa::read_mesh(write("non_manifold_edge.off", off_text(v, f)));
  expect_sane(m);
  EXPECT_EQ(m.num_faces(), 3u);
  EXPECT_EQ(m.num_vertices(), 5u);
}

TEST(ReadMesh, NonManifoldVertexKeepsOneVertex) {
  // Two tetrahedra touching at vertex 0: CGAL's orientation duplicates it;
  // read_mesh maps the copy back.
  const std::vector<Vertex> v = {{0, 0, 0},  {1, 0, 0},  {0, 1, 0}, {0, 0, 1},
                                 {-1, 0, 0}, {0, -1, 0}, {0, 0, -1}};
  const std::vector<Face> f = {{0, 2, 1}, {0, 1, 3}, {0, 3, 2}, {1, 2, 3},
                               {0, 4, 5}, {0, 6, 4}, {0, 5, 6}, {4, 6, 5}};
  const hvsa::Mesh m = hvsa::read_mesh(write("bowtie.off", off_text(v, f)));
  expect_sane(m);
  EXPECT_EQ(m.num_vertices(), 7u);
  EXPECT_EQ(m.num_faces(), 8u);
  EXPECT_TRUE(closed_and_consistent(m));
}

TEST(ReadMesh, TwoComponents) {
  auto v = cube_vertices();
  auto f = cube_triangles();
  for (const Vertex& p : cube_vertices()) v.push_back({p[0] + 3, p[1], p[2]});
  for (const Face& t : cube_triangles()) f.push_back({t[0] + 8, t[1] + 8, t[2] + 8});
  const hvsa::Mesh m = hvsa::read_mesh(write("two_cubes.off", off_text(v, f)));
  expect_sane(m);
  EXPECT_EQ(m.num_faces(), 24u);
  EXPECT_EQ(m.num_vertices(), 16u);
  EXPECT_TRUE(closed_and_consistent(m));
  EXPECT_NEAR(signed_volume(m), 2.0, 1e-12);
}

TEST(ReadMesh, OpenBoxHasABoundary) {
  auto f = cube_quads();
  f.erase(f.begin() + 1);  // no top
  const hvsa::Mesh m = hvsa::read_mesh(write("open_box.obj", obj_text(cube_vertices(), f)));
  expect_sane(m);
  EXPECT_EQ(m.num_faces(), 10u);
  EXPECT_EQ(m.input_face_count, 5u);
  EXPECT_TRUE(consistently_oriented(m));
  EXPECT_FALSE(closed_and_consistent(m));
}

TEST(ReadMesh, DuplicateFacesAreKept) {
  auto f = cube_triangles();
  f.push_back(f[4]);
  const hvsa::Mesh m = hvsa::read_mesh(write("duplicate_face.off", off_text(cube_vertices(), f)));
  expect_sane(m);
  EXPECT_EQ(m.num_faces(), 13u);
}

TEST(ReadMesh, IsolatedVerticesAreKept) {
  auto v = cube_vertices();
  v.push_back({5, 5, 5});
  const hvsa::Mesh m = hvsa::read_mesh(write("isolated.off", off_text(v, cube_triangles())));
  EXPECT_EQ(m.num_vertices(), 9u);
  EXPECT_EQ(m.num_faces(), 12u);
}

// ---------------------------------------------------------------------------
// Errors.

TEST(ReadMeshErrors, MissingFile) {
  const std::string path = (temp().path() / "does_not_exist.off").string();
  EXPECT_NE(error_of(path).find("cannot open file (No such file or directory)"), std::string::npos);
}

TEST(ReadMeshErrors, Directory) {
  const fs::path dir = temp().path() / "folder.off";
  fs::create_directories(dir);
  EXPECT_NE(error_of(dir.string()).find("cannot open file (Is a directory)"), std::string::npos);
}

TEST(ReadMeshErrors, UnknownExtensionComesFirst) {
  const std::string path = (temp().path() / "does_not_exist.xyz").string();
  EXPECT_EQ(error_of(path),
            path + ": unknown extension '.xyz' (expected .off, .obj, .ply or .stl)");
}

TEST(ReadMeshErrors, EmptyAsciiStlHasNoFaces) {
  const std::string path = write("no_facets.stl", "solid empty\nendsolid empty\n");
  EXPECT_EQ(error_of(path), path + ": mesh has no faces");
}

class BadInputTest : public ::testing::TestWithParam<BadInput> {};

TEST_P(BadInputTest, GivesItsMessage) {
  const BadInput& bad = GetParam();
  const std::string path = write(bad.file_name, bad.content);
  const std::string message = error_of(path);
  EXPECT_NE(message.find(bad.expected_phrase), std::string::npos)
      << "expected: " << bad.expected_phrase << "\ngot:      " << message;
  const std::string prefix =
      bad.line > 0 ? path + ":" + std::to_string(bad.line) + ": " : path + ": ";
  EXPECT_EQ(message.rfind(prefix, 0), 0u) << "expected prefix: " << prefix << "\ngot: " << message;
  fs::remove(path);
}

INSTANTIATE_TEST_SUITE_P(Catalogue, BadInputTest, ::testing::ValuesIn(bad_inputs()),
                         [](const auto& param_info) { return param_info.param.name; });

TEST(BadInputCatalogue, NamesAndFilesAreUnique) {
  std::map<std::string, int> names, files;
  for (const BadInput& b : bad_inputs()) {
    EXPECT_EQ(++names[b.name], 1) << b.name;
    EXPECT_EQ(++files[b.file_name], 1) << b.file_name;
  }
}

// ---------------------------------------------------------------------------
// Mutated files and random soups: a sane mesh or an InputError, never a crash.

void expect_mesh_or_input_error(const std::string& path, const std::string& what) {
  try {
    const hvsa::Mesh m = hvsa::read_mesh(path);
    expect_sane(m);
  } catch (const hvsa::InputError& e) {
    const std::string message = e.what();
    EXPECT_EQ(message.rfind(path + ":", 0), 0u) << what << ": " << message;
    EXPECT_EQ(message.find('\n'), std::string::npos) << what << ": " << message;
  } catch (const std::exception& e) {
    ADD_FAILURE() << what << ": " << e.what();
  }
}

TEST(ReadMeshRobustness, MutatedFiles) {
  const std::vector<std::pair<std::string, std::string>> bases = {
      {"m.off", cube_quads_off()},
      {"m.obj", cube_obj()},
      {"m.ply", ply_ascii(cube_vertices(), cube_quads())},
      {"mb.ply", ply_binary(cube_vertices(), cube_quads())},
      {"m.stl", stl_ascii(cube_soup())},
      {"mb.stl", stl_binary(cube_soup())},
  };
  std::mt19937 rng(20240607);
  const std::string pieces[] = {" ",           "\n",        "-1",    "0",  "7",
                                "99999999999", "nan",       "1e400", "#",  "x",
                                "4",           "3 0 1 2\n", "/",     "\t", std::string(1, '\0')};
  for (const auto& [name, base] : bases) {
    for (int trial = 0; trial < 150; ++trial) {
      std::string s = base;
      const int edits = 1 + int(rng() % 3);
      for (int e = 0; e < edits && !s.empty(); ++e) {
        const std::size_t at = rng() % s.size();
        switch (rng() % 4) {
          case 0:
            s.resize(at);
            break;
          case 1:
            s[at] = char(rng() % 256);
            break;
          case 2:
            s.insert(at, pieces[rng() % std::size(pieces)]);
            break;
          case 3:
            s.erase(at, 1 + rng() % 8);
            break;
        }
      }
      const std::string what = name + " trial " + std::to_string(trial);
      expect_mesh_or_input_error(write(name, s), what);
    }
  }
}

TEST(ReadMeshRobustness, RandomPolygonSoups) {
  // Few vertices, many polygons: non-manifold edges and vertices, repeated
  // indices, duplicates, opposite orientations, all at once.
  std::mt19937 rng(7);
  for (int trial = 0; trial < 200; ++trial) {
    std::vector<Vertex> v;
    const int nv = 3 + int(rng() % 6);
    for (int i = 0; i < nv; ++i)
      v.push_back({float(rng() % 3), float(rng() % 3), float(rng() % 3)});
    std::vector<Face> f;
    const int nf = 1 + int(rng() % 12);
    for (int i = 0; i < nf; ++i) {
      Face face(3 + rng() % 3);
      for (int& x : face) x = int(rng() % nv);
      f.push_back(face);
    }
    const std::string path = write("random.off", off_text(v, f));
    const hvsa::Mesh m = hvsa::read_mesh(path);
    expect_sane(m);
    EXPECT_EQ(m.num_input_faces(), f.size()) << trial;
    std::size_t triangles = 0;
    for (const Face& face : f) triangles += face.size() - 2;
    EXPECT_EQ(m.num_faces(), triangles) << trial;
  }
}

}  // namespace

// Regression: polygons with more than four corners were fanned from their
// first vertex, covering area outside non-convex polygons.
TEST(IoRegression, NonConvexPolygonsAreTriangulatedInside) {
  const auto dir = std::filesystem::temp_directory_path() / ("hvsa_io_star_" + std::to_string(::getpid()));
  std::filesystem::create_directories(dir);
  const std::string path = (dir / "star.off").string();
  {
    // A 12-pointed star prism: radii alternate 1 and 0.5.
    std::ofstream out(path);
    out.precision(17);
    out << "OFF\n24 14 0\n";
    for (int z = 0; z < 2; ++z)
      for (int i = 0; i < 12; ++i) {
        const double r = i % 2 ? 0.5 : 1.0, a = 2 * M_PI * i / 12;
        out << r * std::cos(a) << ' ' << r * std::sin(a) << ' ' << z << '\n';
      }
    out << "12";
    for (int i = 11; i >= 0; --i) out << ' ' << i;
    out << "\n12";
    for (int i = 12; i < 24; ++i) out << ' ' << i;
    out << '\n';
    for (int i = 0; i < 12; ++i) out << "4 " << i << ' ' << (i + 1) % 12 << ' ' << 12 + (i + 1) % 12 << ' ' << 12 + i << '\n';
  }
  const hvsa::Mesh m = hvsa::read_mesh(path);
  EXPECT_EQ(m.num_input_faces(), 14u);
  EXPECT_EQ(m.num_faces(), 2u * 10 + 12 * 2);
  double area = 0;
  for (const auto& t : m.triangles)
    area += 0.5 * (m.positions[t[1]] - m.positions[t[0]]).cross(m.positions[t[2]] - m.positions[t[0]]).norm();
  // Star area: 12 triangles (centre, outer i, inner i±1) of ½·1·0.5·sin 30°, twice; sides 12 quads.
  const double star = 12 * 0.5 * 1.0 * 0.5 * std::sin(M_PI / 6);
  const double side = std::sqrt(1 + 0.25 - 2 * 0.5 * std::cos(M_PI / 6));
  EXPECT_NEAR(area, 2 * star + 12 * side, 1e-9);
  std::filesystem::remove_all(dir);
}

// Regression: a binary STL with more records than its header announces was
// read short without a word.
TEST(IoRegression, BinarySTLWithMoreDataThanAnnouncedIsRejected) {
  const auto dir = std::filesystem::temp_directory_path() / ("hvsa_io_stl_" + std::to_string(::getpid()));
  std::filesystem::create_directories(dir);
  const std::string path = (dir / "two.stl").string();
  {
    std::string bytes(80, ' ');
    const std::uint32_t announced = 1;
    bytes.append(reinterpret_cast<const char*>(&announced), 4);
    const float tri[2][12] = {{0, 0, 1, 0, 0, 0, 1, 0, 0, 0, 1, 0}, {0, 0, 1, 1, 0, 0, 1, 1, 0, 0, 1, 0}};
    for (const auto& t : tri) {
      bytes.append(reinterpret_cast<const char*>(t), sizeof t);
      bytes.append(2, '\0');
    }
    std::ofstream(path, std::ios::binary) << bytes;
  }
  try {
    hvsa::read_mesh(path);
    ADD_FAILURE() << "no error";
  } catch (const hvsa::InputError& e) {
    EXPECT_NE(std::string(e.what()).find("announces 1 triangles but the file holds data for 2"),
              std::string::npos) << e.what();
  }
  std::filesystem::remove_all(dir);
}

// Regressions of the stricter readers: valid files they must not refuse.
TEST(IoRegression, ValidEdgeCasesStayReadable) {
  // FLT_MAX as printed with 8 or 9 digits rounds to FLT_MAX: it fits a float.
  const std::string head =
      "ply\nformat ascii 1.0\nelement vertex 3\nproperty float x\nproperty float y\n"
      "property float z\nelement face 1\nproperty list uchar int vertex_indices\nend_header\n";
  const hvsa::Mesh big = hvsa::read_mesh(
      write("flt_max.ply", head + "0 0 0\n3.40282347e+38 0 0\n0 -3.4028235e+38 0\n3 0 1 2\n"));
  EXPECT_EQ(big.num_faces(), 1u);
  EXPECT_EQ(big.positions[big.triangles[0][1]].x() + big.positions[big.triangles[0][2]].x() +
                big.positions[big.triangles[0][0]].x(),
            double(std::numeric_limits<float>::max()));
  // nOFF: a dimension line before the counts.
  const hvsa::Mesh n = hvsa::read_mesh(write("n.off", "nOFF\n3\n3 1 0\n0 0 0\n1 0 0\n0 1 0\n3 0 1 2\n"));
  EXPECT_EQ(n.num_faces(), 1u);
  // OFF with colours after the indices, comments, CRLF, no final newline.
  const hvsa::Mesh c = hvsa::read_mesh(
      write("c.off", "OFF # a comment\r\n3 1 0\r\n0 0 0\r\n1 0 0\r\n# between\r\n0 1 0\r\n3 0 1 2 255 0 0"));
  EXPECT_EQ(c.num_faces(), 1u);
}

// Regression: upper-case keywords made CGAL take an ASCII STL for binary.
TEST(IoRegression, AsciiStlKeywordsInUpperCase) {
  const hvsa::Mesh m = hvsa::read_mesh(write(
      "upper.stl",
      "SOLID T\nFACET NORMAL 0 0 1\nOUTER LOOP\nVERTEX 0 0 0\nVERTEX 1 0 0\nVERTEX 0 1E0 0\n"
      "ENDLOOP\nENDFACET\nEndSolid T\n"));
  ASSERT_EQ(m.num_faces(), 1u);
  ASSERT_EQ(m.num_vertices(), 3u);
  EXPECT_NEAR(m.positions[m.triangles[0][2]].y() + m.positions[m.triangles[0][1]].y() +
                  m.positions[m.triangles[0][0]].y(), 1.0, 0.0);
}

// Regression: a UTF-8 byte-order mark made the OFF header unreadable.
TEST(IoRegression, Utf8ByteOrderMarkIsIgnored) {
  const auto dir = std::filesystem::temp_directory_path() / ("hvsa_io_bom_" + std::to_string(::getpid()));
  std::filesystem::create_directories(dir);
  const std::string path = (dir / "bom.off").string();
  std::ofstream(path, std::ios::binary) << "\xEF\xBB\xBFOFF\n3 1 0\n0 0 0\n1 0 0\n0 1 0\n3 0 1 2\n";
  const hvsa::Mesh m = hvsa::read_mesh(path);
  EXPECT_EQ(m.num_faces(), 1u);
  EXPECT_EQ(m.num_vertices(), 3u);
  // Regression: in an ASCII STL the mark hid the "solid" keyword and the
  // file was read as binary garbage (78 components, diagonal 3e34).
  const std::string stl = (dir / "bom.stl").string();
  std::ofstream(stl, std::ios::binary) << "\xEF\xBB\xBF" + stl_ascii(cube_soup());
  const hvsa::Mesh cube = hvsa::read_mesh(stl);
  EXPECT_EQ(cube.num_faces(), 12u);
  EXPECT_EQ(cube.num_vertices(), 8u);
  std::filesystem::remove_all(dir);
}
