// Offscreen pictures: what a rendered cube shows, determinism, degenerate
// meshes, and `hvsa render` end to end.
#include <gtest/gtest.h>
#include <sys/wait.h>

#include <chrono>
#include <filesystem>
#include <fstream>
#include <map>
#include <sstream>

#include "hvsa/errors.h"
#include "hvsa/io.h"
#include "png_image.h"
#include "render.h"
#include "support/cli_run.h"
#include "support/shapes.h"

namespace fs = std::filesystem;
using hvsa::cli::Image;
using hvsa::cli::Rgb;

namespace {

// Six saturated colours, one per cube side (-z, +z, -y, +y, -x, +x), that
// shading keeps apart: it scales all channels alike, so the set of strong
// channels identifies the colour.
const Rgb kSideColors[6] = {{255, 0, 0},   {0, 255, 0},   {0, 0, 255},
                            {255, 255, 0}, {255, 0, 255}, {0, 255, 255}};

std::vector<Rgb> cube_side_colors(const hvsa::Mesh& cube, int n) {
  std::vector<Rgb> colors;
  for (std::size_t t = 0; t < cube.num_faces(); ++t) colors.push_back(kSideColors[t / (2 * n * n)]);
  return colors;
}

Rgb pixel(const Image& im, int x, int y) {
  const auto* p = &im.rgb[(std::size_t(y) * im.width + x) * 3];
  return {p[0], p[1], p[2]};
}

// Which channels are strong: a bit mask (r = 1, g = 2, b = 4), or -1 for a
// dark or washed-out pixel (edges, anti-aliasing) that names no colour.
// Tolerance: a channel counts as strong at >= 60 % of the brightest one, as
// weak at <= 25 % of it; the brightest must be at least 40.
int strong_channels(const Rgb& c) {
  const int top = std::max({c[0], c[1], c[2]});
  if (top < 40) return -1;
  int mask = 0;
  for (int k = 0; k < 3; ++k) {
    if (c[k] >= 0.6 * top) mask |= 1 << k;
    else if (c[k] > 0.25 * top) return -1;
  }
  return mask;
}

double coverage(const Image& im, const Rgb& background) {
  std::size_t n = 0;
  for (int y = 0; y < im.height; ++y)
    for (int x = 0; x < im.width; ++x) n += pixel(im, x, y) != background;
  return double(n) / (double(im.width) * im.height);
}

class RenderCube : public ::testing::TestWithParam<bool> {};

TEST_P(RenderCube, ShowsThreeSidesOnTheBackground) {
  const hvsa::Mesh cube = hvsa::test::cube(2);
  hvsa::cli::RenderStyle style;
  style.background = {230, 235, 240};
  const auto view = hvsa::cli::fit_view(cube, hvsa::cli::default_view_direction(), GetParam());
  const Image im = hvsa::cli::decode_png(
      hvsa::cli::encode_png(hvsa::cli::render(cube, cube_side_colors(cube, 2), view, 160, 120, style)));
  ASSERT_EQ(im.width, 160);
  ASSERT_EQ(im.height, 120);
  // The margin keeps the border clear.
  for (int x = 0; x < im.width; ++x) {
    EXPECT_EQ(pixel(im, x, 0), style.background) << x;
    EXPECT_EQ(pixel(im, x, im.height - 1), style.background) << x;
  }
  for (int y = 0; y < im.height; ++y) {
    EXPECT_EQ(pixel(im, 0, y), style.background) << y;
    EXPECT_EQ(pixel(im, im.width - 1, y), style.background) << y;
  }
  // Each visible side covers at least 2 % of the picture.
  std::map<int, int> count;
  for (int y = 0; y < im.height; ++y)
    for (int x = 0; x < im.width; ++x)
      if (pixel(im, x, y) != style.background) ++count[strong_channels(pixel(im, x, y))];
  int visible = 0;
  for (const Rgb& c : kSideColors) visible += count[strong_channels(c)] >= 0.02 * im.width * im.height;
  EXPECT_GE(visible, 3);
  // From the default view (+x, +y, +z side) the three sides facing it.
  for (int side : {1, 3, 5}) EXPECT_GE(count[strong_channels(kSideColors[side])], 0.02 * im.width * im.height) << side;
  const double covered = coverage(im, style.background);
  EXPECT_GT(covered, 0.10);
  EXPECT_LT(covered, 0.90);
}

INSTANTIATE_TEST_SUITE_P(Render, RenderCube, ::testing::Bool(),
                         [](const auto& p) { return p.param ? "perspective" : "orthographic"; });

TEST(Render, ShadingTellsSidesOfOneColourApart) {
  const hvsa::Mesh cube = hvsa::test::cube(1);
  const Image im = hvsa::cli::render(cube, {}, hvsa::cli::fit_view(cube), 120, 90);
  std::map<Rgb, int> grays;
  for (int y = 0; y < im.height; ++y)
    for (int x = 0; x < im.width; ++x) ++grays[pixel(im, x, y)];
  int large = 0;  // background and the three sides, each a flat colour
  for (const auto& [c, n] : grays) large += n > 0.03 * im.width * im.height;
  EXPECT_EQ(large, 4);
}

TEST(Render, NotMirroredNorUpsideDown) {
  // Seen from +z with +y up: +x is right, +y is up.
  hvsa::Mesh m;
  const Rgb red{255, 0, 0}, green{0, 255, 0};
  for (const Eigen::Vector3d& at : {Eigen::Vector3d(1, 0, 0), Eigen::Vector3d(0, 1, 0),
                                    Eigen::Vector3d(-1, -1, 0)}) {
    const int first = int(m.positions.size());
    for (const Eigen::Vector3d& corner : {Eigen::Vector3d(-0.1, -0.1, 0), Eigen::Vector3d(0.1, -0.1, 0),
                                          Eigen::Vector3d(0, 0.1, 0)})
      m.positions.push_back(at + corner);
    m.triangles.push_back({first, first + 1, first + 2});
  }
  const std::vector<Rgb> colors = {red, green, {0, 0, 255}};
  const Image im = hvsa::cli::render(m, colors, hvsa::cli::fit_view(m, Eigen::Vector3d(0, 0, -1)), 100, 100);
  // Centroids of the red and green pixels.
  Eigen::Vector2d sum_red = Eigen::Vector2d::Zero(), sum_green = Eigen::Vector2d::Zero();
  int n_red = 0, n_green = 0;
  for (int y = 0; y < im.height; ++y)
    for (int x = 0; x < im.width; ++x) {
      const int mask = strong_channels(pixel(im, x, y));
      if (mask == 1) sum_red += Eigen::Vector2d(x, y), ++n_red;
      if (mask == 2) sum_green += Eigen::Vector2d(x, y), ++n_green;
    }
  ASSERT_GT(n_red, 0);
  ASSERT_GT(n_green, 0);
  EXPECT_GT(sum_red.x() / n_red, 0.8 * im.width) << "+x on the right";
  EXPECT_LT(sum_green.y() / n_green, 0.2 * im.height) << "+y at the top (rows from the top)";
}

TEST(Render, SameInputSameBytes) {
  const hvsa::Mesh cube = hvsa::test::cube(3);
  const auto colors = cube_side_colors(cube, 3);
  hvsa::cli::RenderStyle style;
  style.edges = true;
  const auto view = hvsa::cli::fit_view(cube, Eigen::Vector3d(-1, -2, -0.5));
  const std::string a = hvsa::cli::encode_png(hvsa::cli::render(cube, colors, view, 200, 150, style));
  const std::string b = hvsa::cli::encode_png(hvsa::cli::render(cube, colors, view, 200, 150, style));
  EXPECT_EQ(a, b);
}

TEST(Render, EdgesDarkenThePicture) {
  const hvsa::Mesh cube = hvsa::test::cube(4);
  const auto view = hvsa::cli::fit_view(cube);
  hvsa::cli::RenderStyle style;
  const Image plain = hvsa::cli::render(cube, {}, view, 160, 120, style);
  style.edges = true;
  const Image edged = hvsa::cli::render(cube, {}, view, 160, 120, style);
  long sum_plain = 0, sum_edged = 0;
  for (std::size_t i = 0; i < plain.rgb.size(); ++i) sum_plain += plain.rgb[i], sum_edged += edged.rgb[i];
  EXPECT_LT(sum_edged, sum_plain);
  EXPECT_GT(sum_edged, 0.8 * sum_plain) << "thin lines, not a dark picture";
}

TEST(Render, DegenerateMeshesRender) {
  const Rgb white{255, 255, 255};
  auto draw = [&](const hvsa::Mesh& m, const Eigen::Vector3d& dir) {
    return hvsa::cli::render(m, {}, hvsa::cli::fit_view(m, dir), 80, 60);
  };
  const Eigen::Vector3d d = hvsa::cli::default_view_direction();
  hvsa::Mesh single;
  single.positions = {{0, 0, 0}, {1, 0, 0}, {0, 1, 0}};
  single.triangles = {{0, 1, 2}};
  EXPECT_GT(coverage(draw(single, d), white), 0.05);

  hvsa::Mesh flat_zero = single;  // all faces of zero area, and one repeated vertex
  flat_zero.positions.push_back({2, 0, 0});
  flat_zero.triangles = {{0, 1, 3}, {1, 1, 2}};
  EXPECT_EQ(coverage(draw(flat_zero, d), white), 0.0);

  hvsa::Mesh point;
  point.positions = {{5, 5, 5}, {5, 5, 5}, {5, 5, 5}};
  point.triangles = {{0, 1, 2}};
  EXPECT_EQ(coverage(draw(point, d), white), 0.0);
  EXPECT_EQ(coverage(draw(hvsa::Mesh{}, d), white), 0.0);

  const hvsa::Mesh plane = hvsa::test::plane_grid(4, Eigen::Vector3d(0, 0, 0), Eigen::Vector3d(1, 0, 0),
                                                  Eigen::Vector3d(0, 1, 0));
  EXPECT_GT(coverage(draw(plane, Eigen::Vector3d(0, 0, -1)), white), 0.5) << "face on";
  EXPECT_LT(coverage(draw(plane, Eigen::Vector3d(1, 0, 0)), white), 0.1) << "edge on";

  // Far from the origin and at extreme scales: the same picture as the unit cube.
  const hvsa::Mesh cube = hvsa::test::cube(2);
  const double reference = coverage(draw(cube, d), white);
  for (const auto& [scale, offset] : std::vector<std::pair<double, double>>{
           {1.0, 1e6}, {1.0, -3e7}, {1e50, 0.0}, {1e-50, 1e-49}, {1e3, 1e9}}) {
    const hvsa::Mesh moved = hvsa::test::transformed(cube, Eigen::Matrix3d::Identity(), scale,
                                                     Eigen::Vector3d::Constant(offset));
    EXPECT_NEAR(coverage(draw(moved, d), white), reference, 0.01) << scale << " " << offset;
  }
}

TEST(Render, BadArgumentsThrow) {
  const hvsa::Mesh cube = hvsa::test::cube(1);
  const auto view = hvsa::cli::fit_view(cube);
  EXPECT_THROW(hvsa::cli::render(cube, std::vector<Rgb>(3), view, 10, 10), hvsa::InputError);
  EXPECT_THROW(hvsa::cli::render(cube, {}, view, 0, 10), hvsa::InputError);
  EXPECT_THROW(hvsa::cli::fit_view(cube, Eigen::Vector3d::Zero()), hvsa::UsageError);
  EXPECT_THROW(hvsa::cli::decode_png("not a png"), hvsa::InputError);
  hvsa::Mesh bad = cube;
  bad.triangles[3][1] = 8;
  EXPECT_THROW(hvsa::cli::render(bad, {}, view, 10, 10), hvsa::InputError);
  EXPECT_THROW(hvsa::cli::fit_view(bad), hvsa::InputError);
}

TEST(Render, SixtyThousandFacesInASecond) {
  // A sphere-like bumpy height field of 2·175² ≈ 61k triangles.
  const hvsa::Mesh m = hvsa::test::height_field(175, 1.0, [](double x, double y) {
    return 0.2 * std::sin(6 * x) * std::cos(5 * y);
  });
  const auto view = hvsa::cli::fit_view(m);
  hvsa::cli::RenderStyle style;
  style.edges = true;
  const auto start = std::chrono::steady_clock::now();
  const std::string png = hvsa::cli::encode_png(hvsa::cli::render(m, {}, view, 1200, 900, style));
  const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  std::printf("61k triangles, 1200x900, edges: %.3f s\n", seconds);
  EXPECT_LT(seconds, 5.0) << "generous: shared CI machines";
}

// ---- hvsa render, run as a program ----

using hvsa::test::read_all;
using hvsa::test::RunResult;

class RenderCli : public hvsa::test::CliTest {
 protected:
  // An approximate output directory of a 4x4-per-side cube.
  fs::path approximated() {
    const std::string mesh = (dir_ / "cube.off").string();
    hvsa::test::write_off(mesh, hvsa::test::cube(4));
    const fs::path out = dir_ / "approx";
    const RunResult r = run("approximate " + mesh + " -k 6 -q --primitives plane --error-samples 2000 -o " + out.string());
    EXPECT_EQ(r.code, 0) << r.err;
    return out;
  }
  static std::vector<std::string> pngs_and_temporaries(const fs::path& dir) {
    std::vector<std::string> found;
    for (const auto& e : fs::recursive_directory_iterator(dir)) {
      const std::string name = e.path().filename().string();
      if (name.find(".png") != std::string::npos || name.find(".tmp") != std::string::npos)
        found.push_back(name);
    }
    return found;
  }
  static Image decode(const fs::path& p) { return hvsa::cli::decode_png(read_all(p), p.string()); }
};

TEST_F(RenderCli, DirectoryGivesOnePicturePerOutput) {
  const fs::path out = approximated();
  // A coarse mesh where approximate's remeshing would put it.
  const hvsa::Mesh coarse = hvsa::test::cube(1);
  hvsa::write_colored_ply((out / "remeshed.ply").string(), coarse,
                          std::vector<Rgb>(coarse.num_faces(), Rgb{9, 9, 9}));
  const RunResult r = run("render " + out.string() + " --width 200 --height 150 --edges");
  ASSERT_EQ(r.code, 0) << r.err;
  for (const char* name : {"segmentation_region.png", "segmentation_type.png", "remeshed.png"}) {
    ASSERT_TRUE(fs::exists(out / name)) << name;
    const Image im = decode(out / name);
    EXPECT_EQ(im.width, 200);
    EXPECT_EQ(im.height, 150);
    const double covered = coverage(im, {255, 255, 255});
    EXPECT_GT(covered, 0.1) << name;
    EXPECT_LT(covered, 0.9) << name;
  }
  // By type, a cube of planes is all gray; by region it is not.
  const Image type = decode(out / "segmentation_type.png");
  for (std::size_t i = 0; i + 2 < type.rgb.size(); i += 3)
    ASSERT_TRUE(type.rgb[i] == type.rgb[i + 1] && type.rgb[i + 1] == type.rgb[i + 2]) << i;
  const Image region = decode(out / "segmentation_region.png");
  bool colourful = false;
  for (std::size_t i = 0; i + 2 < region.rgb.size(); i += 3)
    colourful |= std::abs(region.rgb[i] - region.rgb[i + 2]) > 40;
  EXPECT_TRUE(colourful);
  // Elsewhere with -o, and the same bytes again.
  ASSERT_EQ(run("render " + out.string() + " -q --width 200 --height 150 --edges -o " +
                (dir_ / "pics").string()).code, 0);
  EXPECT_EQ(read_all(dir_ / "pics" / "segmentation_region.png"), read_all(out / "segmentation_region.png"));
}

TEST_F(RenderCli, SingleMesh) {
  const std::string mesh = (dir_ / "cube.off").string();
  hvsa::test::write_off(mesh, hvsa::test::cube(2));
  const fs::path png = dir_ / "cube.png";
  const RunResult r = run("render " + mesh + " -q --width 64 --height 48 --view 0,0,1 --perspective -o " +
                          png.string());
  ASSERT_EQ(r.code, 0) << r.err;
  EXPECT_EQ(r.err, "");
  const Image im = decode(png);
  EXPECT_EQ(im.width, 64);
  // From +z the cube is one square side: a single gray.
  EXPECT_EQ(pixel(im, 32, 24), pixel(im, 30, 20));
}

TEST_F(RenderCli, BadDirectoriesExitOneWithOneLineAndNoPicture) {
  const fs::path good = approximated();
  struct Case {
    const char* file;
    std::string content;  // empty: removed
    const char* phrase;
  };
  const std::string labels = read_all(good / "labels.txt");
  const std::string proxies = read_all(good / "proxies.json");
  const std::vector<Case> cases = {
      {"labels.txt", "", "labels.txt: cannot open"},
      {"labels.txt", "0\n1\nx\n", "labels.txt:3: 'x' is not a region id"},
      {"labels.txt", "0\n1\n2\n", "3 labels for a mesh of 192 faces"},
      {"labels.txt", labels + "0\n", "193 labels"},
      {"labels.txt", "99999\n" + labels.substr(labels.find('\n') + 1), "labels.txt:1: region 99999"},
      {"projected.ply",
       "ply\nformat ascii 1.0\nelement vertex 3\nproperty float x\nproperty float y\n"
       "property float z\nelement face 1\nproperty list uchar int vertex_indices\nend_header\n"
       "0 0 0\n1 0 0\n0 1 0\n3 0 1 2\n",
       "projected.ply of another mesh"},
      {"proxies.json", "", "proxies.json: cannot open"},
      {"proxies.json", "{\n\"proxies\": [\n}", "proxies.json:3: invalid JSON"},
      {"proxies.json", "{\"proxies\": [{\"type\": \"hyperboloid\", \"faces\": []}]}", "unknown type 'hyperboloid'"},
      {"proxies.json", "{\"proxies\": [{\"type\": \"plane\", \"faces\": [0, 1]}]}", "face 2 is in no proxy"},
      {"proxies.json", "{\"proxies\": [{\"type\": \"plane\", \"faces\": [192]}]}", "'192' is not a face index"},
      {"report.json", "", "report.json: cannot open"},
      {"report.json", "{\"mesh\": 3}", "no \"mesh\""},
      {"report.json", "{\"mesh\": {\"path\": \"" + (dir_ / "gone.off").string() + "\"}}", "gone.off does not exist"},
      {"report.json", "[1, 2", "report.json:1: invalid JSON"},
  };
  for (const auto& c : cases) {
    const fs::path bad = dir_ / "bad";
    fs::remove_all(bad);
    fs::copy(good, bad);
    if (c.content.empty()) fs::remove(bad / c.file);
    else std::ofstream(bad / c.file, std::ios::binary) << c.content;
    const RunResult r = run("render " + bad.string() + " --width 40 --height 30");
    EXPECT_EQ(r.code, 1) << c.phrase << "\n" << r.err;
    EXPECT_EQ(std::count(r.err.begin(), r.err.end(), '\n'), 1) << r.err;
    EXPECT_EQ(r.err.rfind("hvsa: error: ", 0), 0u) << r.err;
    EXPECT_NE(r.err.find(c.phrase), std::string::npos) << r.err;
    EXPECT_TRUE(pngs_and_temporaries(bad).empty()) << c.phrase;
  }
  const RunResult missing = run("render " + (dir_ / "nothing").string());
  EXPECT_EQ(missing.code, 1);
  EXPECT_NE(missing.err.find("no such file or directory"), std::string::npos) << missing.err;
}

TEST_F(RenderCli, AFailedWriteLeavesNoPicture) {
  const fs::path out = approximated();
  fs::create_directories(out / "segmentation_type.png");  // in the way
  const RunResult r = run("render " + out.string() + " --width 40 --height 30");
  EXPECT_EQ(r.code, 1) << r.err;
  EXPECT_NE(r.err.find("segmentation_type.png: exists and is not a regular file"), std::string::npos) << r.err;
  EXPECT_FALSE(fs::exists(out / "segmentation_region.png"));
}

TEST_F(RenderCli, NoOpenGLContextIsAnErrorNotACrash) {
  const fs::path out = approximated();
  ::setenv("GALLIUM_DRIVER", "no-such-driver", 1);  // for the child; unset before this process draws
  const RunResult r = run("render " + out.string() + " --width 40 --height 30");
  ::unsetenv("GALLIUM_DRIVER");
  EXPECT_EQ(r.code, 1) << r.err;
  EXPECT_EQ(std::count(r.err.begin(), r.err.end(), '\n'), 1) << r.err;
  EXPECT_NE(r.err.find("cannot create an offscreen OpenGL context"), std::string::npos) << r.err;
  EXPECT_TRUE(pngs_and_temporaries(out).empty());
}

TEST_F(RenderCli, UsageErrorsExitTwo) {
  const fs::path out = approximated();
  for (const char* args : {"--view 0,0,0", "--view 1,2", "--view 1,2,x", "--view 1,2,3,4",
                           "--width 0", "--height -5", "--frobnicate"}) {
    const RunResult r = run("render " + out.string() + " " + args);
    EXPECT_EQ(r.code, 2) << args << "\n" << r.err;
    EXPECT_EQ(std::count(r.err.begin(), r.err.end(), '\n'), 1) << r.err;
    EXPECT_TRUE(pngs_and_temporaries(out).empty()) << args;
  }
}

}  // namespace
