// The command line end to end: exit codes, one-line errors, no output on
// failure, and the four files on success.
#include <gtest/gtest.h>
#include <sys/stat.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>

#include "hvsa/io.h"
#include "support/bad_inputs.h"
#include "support/cad_parts.h"
#include "support/cli_run.h"
#include "support/shapes.h"

namespace fs = std::filesystem;

namespace {

using hvsa::test::read_all;
using hvsa::test::RunResult;

class Cli : public hvsa::test::CliTest {
 protected:
  std::string cube_off() {
    const std::string p = (dir_ / "cube.off").string();
    hvsa::test::write_off(p, hvsa::test::cube(2));
    return p;
  }
  static int lines(const std::string& s) { return int(std::count(s.begin(), s.end(), '\n')); }
  // Runs each case (placeholders replaced) and checks exit code, one-line
  // error with the phrase, and that `out` was not created.
  struct Case {
    const char* args;
    const char* phrase;
  };
  void expect_errors(const std::vector<Case>& cases, int code,
                     const std::vector<std::pair<std::string, std::string>>& placeholders,
                     const std::string& out) {
    for (const auto& c : cases) {
      std::string args = c.args;
      for (const auto& [key, value] : placeholders)
        if (auto p = args.find(key); p != std::string::npos) args.replace(p, key.size(), value);
      const RunResult r = run(args);
      EXPECT_EQ(r.code, code) << args << "\n" << r.err;
      EXPECT_EQ(lines(r.err), 1) << args << "\n" << r.err;
      EXPECT_NE(r.err.find(c.phrase), std::string::npos) << args << "\n" << r.err;
      EXPECT_FALSE(fs::exists(out)) << args;
    }
  }
};

// Defects the reader keeps are named on stderr and counted in report.json;
// a clean mesh gets no such line.
TEST_F(Cli, DefectsOfTheInputAreNamedAndCounted) {
  const std::string clean = cube_off(), out = (dir_ / "clean").string();
  RunResult r = run("approximate " + clean + " -k 6 -o " + out + " --primitives plane --error-samples 0");
  ASSERT_EQ(r.code, 0) << r.err;
  EXPECT_EQ(r.err.find("kept as read"), std::string::npos) << r.err;
  auto report = nlohmann::json::parse(read_all(fs::path(out) / "report.json"));
  EXPECT_EQ(report["mesh"]["defects"]["duplicate_triangles"], 0);
  EXPECT_EQ(report["mesh"]["defects"]["non_manifold_edges"], 0);

  hvsa::Mesh twice = hvsa::test::cube(2);
  twice.triangles.push_back(twice.triangles[0]);
  const std::string mesh = (dir_ / "twice.off").string(), out2 = (dir_ / "twice").string();
  hvsa::test::write_off(mesh, twice);
  r = run("approximate " + mesh + " -k 6 -o " + out2 + " --primitives plane --error-samples 0");
  ASSERT_EQ(r.code, 0) << r.err;
  EXPECT_NE(r.err.find("1 duplicate triangle, 3 non-manifold edges, kept as read"), std::string::npos) << r.err;
  report = nlohmann::json::parse(read_all(fs::path(out2) / "report.json"));
  EXPECT_EQ(report["mesh"]["defects"]["duplicate_triangles"], 1);
  EXPECT_EQ(report["mesh"]["defects"]["non_manifold_edges"], 3);
  r = run("approximate " + mesh + " -k 6 -o " + out2 + " --primitives plane --error-samples 0 -q");
  EXPECT_EQ(r.err, "") << "--quiet";
}

TEST_F(Cli, WritesTheFourOutputs) {
  const std::string mesh = cube_off(), out = (dir_ / "out").string();
  const RunResult r = run("approximate " + mesh + " -k 6 -o " + out + " --quiet --primitives plane");
  ASSERT_EQ(r.code, 0) << r.err;
  EXPECT_EQ(r.err, "") << "--quiet";
  // labels.txt: one id per input face.
  std::istringstream labels(read_all(fs::path(out) / "labels.txt"));
  std::vector<int> ids;
  for (int id; labels >> id;) ids.push_back(id);
  ASSERT_EQ(ids.size(), 48u);
  EXPECT_EQ(*std::max_element(ids.begin(), ids.end()), 5);
  const auto proxies = nlohmann::json::parse(read_all(fs::path(out) / "proxies.json"));
  ASSERT_EQ(proxies["proxies"].size(), 6u);
  std::size_t faces = 0;
  for (const auto& p : proxies["proxies"]) {
    EXPECT_EQ(p["type"], "plane");
    const auto n = p["parameters"]["normal"];
    EXPECT_NEAR(std::abs(n[0].get<double>()) + std::abs(n[1].get<double>()) +
                    std::abs(n[2].get<double>()), 1.0, 1e-9) << "axis-aligned unit normal";
    EXPECT_NEAR(p["area"].get<double>(), 1.0, 1e-9);
    EXPECT_NEAR(p["energy"].get<double>(), 0.0, 1e-9);
    for (int f : p["faces"]) EXPECT_EQ(ids[f], p["id"].get<int>());
    faces += p["faces"].size();
  }
  EXPECT_EQ(faces, 48u);
  const auto report = nlohmann::json::parse(read_all(fs::path(out) / "report.json"));
  EXPECT_EQ(report["options"]["k"], 6);
  EXPECT_TRUE(report["energy_per_iteration"].is_array());
  for (const char* phase : {"read", "seeding", "lloyd", "teleport", "write", "total"})
    EXPECT_TRUE(report["seconds"][phase].is_number()) << phase;
  const std::string ply = read_all(fs::path(out) / "segmentation.ply");
  EXPECT_EQ(ply.rfind("ply\nformat binary_little_endian 1.0\n", 0), 0u);
  EXPECT_NE(ply.find("element face 48\n"), std::string::npos);
  EXPECT_NE(ply.find("property uchar red\n"), std::string::npos);
  for (const auto& e : fs::directory_iterator(out))
    EXPECT_EQ(e.path().string().find(".tmp"), std::string::npos) << "no temporary file left";
}

TEST_F(Cli, SameSeedSameOutput) {
  const std::string mesh = cube_off();
  ASSERT_EQ(run("approximate " + mesh + " -k 9 --seeding random --seed 5 --error-samples 2000 -q -o " + (dir_ / "a").string()).code, 0);
  ASSERT_EQ(run("approximate " + mesh + " -k 9 --seeding random --seed 5 --error-samples 2000 -q -o " + (dir_ / "b").string()).code, 0);
  EXPECT_EQ(read_all(dir_ / "a" / "labels.txt"), read_all(dir_ / "b" / "labels.txt"));
  EXPECT_EQ(read_all(dir_ / "a" / "proxies.json"), read_all(dir_ / "b" / "proxies.json"));
}

TEST_F(Cli, HelpExplainsEveryOption) {
  const RunResult r = run("approximate --help");
  EXPECT_EQ(r.code, 0);
  for (const char* opt : {"-k", "--metric", "--seeding", "--seed", "--max-iters", "--tol", "-o",
                          "--quiet", "--teleports", "--teleport-batch", "--curvature-rings",
                          "--max-radius-ratio", "--max-axis-spread", "l21", "hierarchical"})
    EXPECT_NE(r.out.find(opt), std::string::npos) << opt;
}


// --teleports all and --faces auto replaced the sentinels -1 and 0, which
// still work for one version, with a warning; the results are the same.
TEST_F(Cli, OldSpellingsOfAllAndAutoWarnAndGiveTheSameResult) {
  const std::string mesh = cube_off();
  const RunResult old = run("approximate " + mesh + " -k 9 --teleports -1 --faces 0 --error-samples 2000 -q -o " + (dir_ / "old").string());
  ASSERT_EQ(old.code, 0) << old.err;
  EXPECT_NE(old.err.find("--teleports -1 is deprecated, write --teleports all"), std::string::npos) << old.err;
  EXPECT_NE(old.err.find("--faces 0 is deprecated, write --faces auto"), std::string::npos) << old.err;
  const RunResult now = run("approximate " + mesh + " -k 9 --teleports all --faces auto --error-samples 2000 -q -o " + (dir_ / "new").string());
  ASSERT_EQ(now.code, 0) << now.err;
  EXPECT_EQ(now.err, "");
  for (const char* f : {"labels.txt", "proxies.json", "remeshed.ply"})
    EXPECT_EQ(read_all(dir_ / "old" / f), read_all(dir_ / "new" / f)) << f;
  const RunResult none = run("approximate " + mesh + " -k 9 --teleports 0 --faces 24 --error-samples 2000 -q -o " + (dir_ / "none").string());
  ASSERT_EQ(none.code, 0) << none.err;
  EXPECT_NE(read_all(dir_ / "none" / "report.json").find("\"max_teleports\": 0"), std::string::npos);
  EXPECT_NE(read_all(dir_ / "none" / "report.json").find("\"target_faces\": 24"), std::string::npos);
}

TEST_F(Cli, UsageErrorsExitTwoWithOneLine) {
  const std::string mesh = cube_off(), out = (dir_ / "out").string();
  const std::vector<Case> cases = {
      {"", "subcommand"},
      {"approximate MESH -k 0 -o OUT", "at least 1"},
      {"approximate MESH -k -3 -o OUT", "at least 1"},
      {"approximate MESH -k abc -o OUT", "abc"},
      {"approximate MESH -o OUT", "proxies"},
      {"approximate MESH -k 6", "-o"},
      {"approximate MESH -k 6 -o OUT --metric l3", "l3"},
      {"approximate MESH -k 6 -o OUT --seeding best", "best"},
      {"approximate MESH -k 6 -o OUT --max-iters 0", "max-iters"},
      {"approximate MESH -k 6 -o OUT --tol -1", "tol"},
      {"approximate MESH -k 6 -o OUT --frobnicate", "frobnicate"},
      {"approximate MESH -k 6 -o OUT --primitives plane,hyperboloid", "hyperboloid"},
      {"approximate MESH -k 6 -o OUT --color-by mood", "mood"},
      {"approximate MESH -k 6 -o OUT --seed -1", "non-negative"},
      {"approximate MESH -k 6 -o OUT --error-samples 99999999999999", "--error-samples"},
      {"approximate MESH -k 6 -o OUT --tol inf", "finite"},
      {"approximate MESH -k 6 -o OUT --hybrid-tol nan", "--hybrid-tol"},
      {"approximate MESH -k 6 -o OUT --teleport-batch -1", "--teleport-batch"},
      {"approximate MESH -k 6 -o OUT --curvature-rings 0", "--curvature-rings"},
      {"approximate MESH -k 6 -o OUT --max-radius-ratio 0", "finite number > 0"},
      {"approximate MESH -k 6 -o OUT --max-radius-ratio inf", "--max-radius-ratio"},
      {"approximate MESH -k 6 -o OUT --max-axis-spread 1.5", "<= 1"},
      {"approximate MESH -k 6 -o OUT --max-axis-spread -0.1", ">= 0"},
      {"approximate MESH -k 6 -o ''", "empty"},
      {"approximate MESH -k 6 -o OUT --seed 99999999999999999999", "larger"},
      {"transmogrify", "unknown command 'transmogrify'"},
      {"approximate MESH -k 2147483648 -o OUT", "at most 2147483647"},
      {"approximate MESH -k 6 -o OUT --teleports some", "all or a whole number"},
      {"approximate MESH -k 6 -o OUT --teleports -2", "all or a whole number >= 0"},
      {"approximate MESH -k 6 -o OUT --faces 0.5", "auto or a whole number >= 1"},
      {"approximate MESH -k 6 -o OUT --metric 1", "'1' is not one of {l2,l21}"},
  };
  expect_errors(cases, 2, {{"MESH", mesh}, {"OUT", out}}, out);
}

TEST_F(Cli, DataErrorsExitOneWithOneLineNamingTheFile) {
  const std::string mesh = cube_off(), out = (dir_ / "out").string();
  // Two cubes apart: two components.
  const std::string two = (dir_ / "two.off").string();
  hvsa::test::write_off(two, hvsa::test::concatenate(
                                 hvsa::test::cube(1),
                                 hvsa::test::translated(hvsa::test::cube(1), Eigen::Vector3d(3, 0, 0))));
  const std::vector<Case> cases = {
      {"approximate MESH -k 49 -o OUT", "exceeds the number of faces (48)"},
      {"approximate TWO -k 1 -o OUT", "connected components (2): k must be at least 2"},
      {"approximate DIR/none.off -k 3 -o OUT", "none.off"},
  };
  expect_errors(cases, 1, {{"MESH", mesh}, {"TWO", two}, {"DIR", dir_.string()}, {"OUT", out}}, out);
  // An output path that is a file.
  std::ofstream(dir_ / "file").put('x');
  const RunResult r = run("approximate " + mesh + " -k 6 -o " + (dir_ / "file").string());
  EXPECT_EQ(r.code, 1);
  EXPECT_NE(r.err.find("not a directory"), std::string::npos) << r.err;
  // Below a file: refused before any work, nothing created.
  const RunResult below = run("approximate " + mesh + " -k 6 -o " + (dir_ / "file" / "sub").string());
  EXPECT_EQ(below.code, 1);
  EXPECT_EQ(lines(below.err), 1) << below.err;
  EXPECT_NE(below.err.find("cannot create directory"), std::string::npos) << below.err;
  for (const auto& e : fs::directory_iterator(dir_))
    EXPECT_EQ(e.path().filename().string().find(".hvsa-probe"), std::string::npos);
}

TEST_F(Cli, AnOutputThatCannotBeWrittenLeavesNoOtherOutput) {
  // Regression: labels.txt and proxies.json were left behind when
  // segmentation.ply could not be written.
  const std::string mesh = cube_off(), out = (dir_ / "out").string();
  fs::create_directories(fs::path(out) / "segmentation.ply");
  const RunResult r = run("approximate " + mesh + " -k 6 -o " + out);
  EXPECT_EQ(r.code, 1) << r.err;
  EXPECT_EQ(lines(r.err), 1) << r.err;
  EXPECT_NE(r.err.find("segmentation.ply"), std::string::npos) << r.err;
  for (const char* name : {"labels.txt", "proxies.json", "report.json"})
    EXPECT_FALSE(fs::exists(fs::path(out) / name)) << name;
}

TEST_F(Cli, CoordinatesBeyondDoubleRangeOfEnergiesAreRejected) {
  // Regression: a mesh scaled by 1e80 gave null (overflowed) energies.
  for (double scale : {1e80, 1e-90}) {
    const std::string mesh = (dir_ / "scaled.off").string();
    hvsa::test::write_off(mesh, hvsa::test::transformed(hvsa::test::cube(2), Eigen::Matrix3d::Identity(),
                                                        scale, Eigen::Vector3d::Zero()));
    const RunResult r = run("approximate " + mesh + " -k 6 -o " + (dir_ / "out").string());
    EXPECT_EQ(r.code, 1) << r.err;
    EXPECT_NE(r.err.find("rescale the mesh"), std::string::npos) << r.err;
    EXPECT_FALSE(fs::exists(dir_ / "out"));
  }
  // 1e50 still works, with finite output.
  const std::string mesh = (dir_ / "big.off").string();
  hvsa::test::write_off(mesh, hvsa::test::transformed(hvsa::test::cube(2), Eigen::Matrix3d::Identity(),
                                                      1e50, Eigen::Vector3d::Zero()));
  const RunResult r = run("approximate " + mesh + " -k 6 -q -o " + (dir_ / "out").string());
  ASSERT_EQ(r.code, 0) << r.err;
  const std::string json = read_all(dir_ / "out" / "proxies.json");
  EXPECT_EQ(json.find("null"), std::string::npos);
}

TEST_F(Cli, EveryBadInputFileGivesItsError) {
  const auto catalogue = hvsa::test::bad_inputs();
  ASSERT_GE(catalogue.size(), 10u);
  for (const auto& bad : catalogue) {
    const fs::path file = dir_ / bad.file_name;
    {
      std::ofstream f(file, std::ios::binary);
      f.write(bad.content.data(), std::streamsize(bad.content.size()));
    }
    const std::string out = (dir_ / "out").string();
    const RunResult r = run("approximate " + file.string() + " -k 1 -o " + out);
    EXPECT_EQ(r.code, 1) << bad.name << "\n" << r.err;
    EXPECT_EQ(lines(r.err), 1) << bad.name << "\n" << r.err;
    EXPECT_NE(r.err.find(file.string()), std::string::npos) << bad.name << ": names the file\n" << r.err;
    EXPECT_NE(r.err.find(bad.expected_phrase), std::string::npos) << bad.name << "\n" << r.err;
    EXPECT_FALSE(fs::exists(out)) << bad.name;
    fs::remove(file);
  }
}

TEST_F(Cli, DistanceOfAMeshToItselfIsZero) {
  const std::string mesh = cube_off();
  const RunResult r = run("distance " + mesh + " " + mesh + " --samples 5000 -q");
  ASSERT_EQ(r.code, 0) << r.err;
  EXPECT_EQ(r.err, "") << "-q";
  const auto j = nlohmann::json::parse(r.out);
  EXPECT_EQ(j["a"], mesh);
  EXPECT_EQ(j["b"], mesh);
  EXPECT_NEAR(j["diagonal"].get<double>(), std::sqrt(3.0), 1e-15);
  EXPECT_LE(j["hausdorff"]["absolute"].get<double>(), 1e-15);
  EXPECT_LE(j["rms"]["absolute"].get<double>(), 1e-15);
  // 26 vertices, 72 edges and the area samples.
  EXPECT_EQ(j["samples"]["a"], 5000 + 26 + 72);
  for (const char* side : {"a_to_b", "b_to_a"})
    for (const char* key : {"max", "mean", "rms", "max_relative", "rms_relative"})
      EXPECT_TRUE(j[side][key].is_number()) << side << "." << key;
  EXPECT_TRUE(j["seconds"].is_number());
}

TEST_F(Cli, DistanceWritesTheSameJsonToAFile) {
  const std::string a = cube_off(), b = (dir_ / "moved.off").string(), out = (dir_ / "d.json").string();
  hvsa::test::write_off(b, hvsa::test::translated(hvsa::test::cube(2), Eigen::Vector3d(0, 0, 0.5)));
  const RunResult r = run("distance " + a + " " + b + " --samples 2000 --seed 3 -o " + out);
  ASSERT_EQ(r.code, 0) << r.err;
  EXPECT_EQ(r.out, "");
  EXPECT_EQ(lines(r.err), 1) << "the summary";
  const auto j = nlohmann::json::parse(read_all(out));
  // The top of the moved cube is 0.5 above the unit cube, the bottom of the
  // unit cube 0.5 below the moved one.
  EXPECT_NEAR(j["hausdorff"]["absolute"].get<double>(), 0.5, 1e-12);
  EXPECT_NEAR(j["hausdorff"]["relative"].get<double>(), 0.5 / std::sqrt(3.0), 1e-12);
  EXPECT_NEAR(j["a_to_b"]["max"].get<double>(), 0.5, 1e-12);
  EXPECT_NEAR(j["b_to_a"]["max"].get<double>(), 0.5, 1e-12);
  EXPECT_GT(j["rms"]["absolute"].get<double>(), 0.05);
  for (const auto& e : fs::directory_iterator(dir_))
    EXPECT_EQ(e.path().string().find(".tmp"), std::string::npos) << "no temporary file left";
  // Same seed, same numbers (seconds aside).
  ASSERT_EQ(run("distance " + a + " " + b + " --samples 2000 --seed 3 -q").code, 0);
  auto again = nlohmann::json::parse(read_all(dir_ / "stdout"));
  auto first = j;
  again.erase("seconds");
  first.erase("seconds");
  EXPECT_EQ(again, first);
}

TEST_F(Cli, OutputsThatAreNotRegularFilesAreWrittenInPlaceAndLinksFollowed) {
  // Regression: the atomic rename replaced a FIFO (and, as root, a device
  // such as /dev/null) with a regular file. Now they are written to.
  const std::string a = cube_off();
  for (const char* command : {"distance", "simplify"}) {
    const bool json = std::string(command) == "distance";
    const fs::path fifo = dir_ / (json ? "fifo.json" : "fifo.ply"), copy = dir_ / "copy";
    ASSERT_EQ(::mkfifo(fifo.c_str(), 0644), 0);
    // A reader in the background, as a pipeline would have.
    ASSERT_EQ(std::system(("cat " + fifo.string() + " > " + copy.string() + " &").c_str()), 0);
    const std::string args = json ? "distance " + a + " " + a + " --samples 100 -q -o " + fifo.string()
                                  : "simplify " + a + " --faces 6 -q -o " + fifo.string();
    const RunResult r = run(args);
    EXPECT_EQ(r.code, 0) << args << "\n" << r.err;
    EXPECT_TRUE(fs::is_fifo(fifo)) << "the FIFO stays a FIFO";
    for (int i = 0; i < 100 && read_all(copy).empty(); ++i) ::usleep(20000);
    const std::string got = read_all(copy);
    if (json) EXPECT_EQ(nlohmann::json::parse(got)["hausdorff"]["absolute"].get<double>(), 0.0);
    else EXPECT_EQ(got.rfind("ply\n", 0), 0u) << "a PLY came through";
    fs::remove(fifo);
    fs::remove(copy);
  }
  const RunResult null = run("distance " + a + " " + a + " --samples 100 -q -o /dev/null");
  EXPECT_EQ(null.code, 0) << null.err;
  EXPECT_TRUE(fs::is_character_file("/dev/null"));
  // A link to a regular file: the file is written, the link stays a link.
  const fs::path target = dir_ / "target.json", link = dir_ / "link.json";
  std::ofstream(target) << "old\n";
  fs::create_symlink(target.filename(), link);
  const RunResult r = run("distance " + a + " " + a + " --samples 100 -q -o " + link.string());
  ASSERT_EQ(r.code, 0) << r.err;
  EXPECT_TRUE(fs::is_symlink(link));
  EXPECT_EQ(nlohmann::json::parse(read_all(target))["hausdorff"]["absolute"].get<double>(), 0.0);
  // A dangling link is refused.
  fs::create_symlink("nowhere.json", dir_ / "dangling.json");
  const RunResult d = run("distance " + a + " " + a + " -q -o " + (dir_ / "dangling.json").string());
  EXPECT_EQ(d.code, 1);
  EXPECT_NE(d.err.find("symbolic link to nothing"), std::string::npos) << d.err;
}

TEST_F(Cli, AResultLostOnAFullStandardOutputFails) {
  if (!fs::exists("/dev/full")) GTEST_SKIP() << "no /dev/full";
  const std::string a = cube_off();
  const std::string err = (dir_ / "stderr").string();
  const int status = std::system((std::string(HVSA_CLI) + " distance " + a + " " + a +
                                  " --samples 100 -q > /dev/full 2> " + err).c_str());
  ASSERT_TRUE(WIFEXITED(status));
  EXPECT_EQ(WEXITSTATUS(status), 1);
  EXPECT_EQ(read_all(err), "hvsa: error: standard output: write failed\n");
}

TEST_F(Cli, DistanceErrorsExitOneOrTwoWithOneLine) {
  const std::string mesh = cube_off(), out = (dir_ / "d.json").string();
  const std::string flat = (dir_ / "flat.off").string();
  {
    hvsa::Mesh m;
    m.positions = {Eigen::Vector3d(0, 0, 0), Eigen::Vector3d(1, 0, 0), Eigen::Vector3d(2, 0, 0)};
    m.triangles = {{0, 1, 2}};
    hvsa::test::write_off(flat, m);
  }
  // Placeholders are replaced once each: M1, M2, M3 all stand for the cube.
  const std::vector<std::pair<std::string, std::string>> names = {
      {"M1", mesh}, {"M2", mesh}, {"M3", mesh}, {"FLAT", flat}, {"DIR", dir_.string()}, {"OUT", out}};
  expect_errors({{"distance DIR/none.off M1 -o OUT", "none.off"},
                 {"distance M1 DIR/none.off -o OUT", "none.off"},
                 {"distance M1 FLAT -o OUT", "flat.off: mesh has no face of positive area"},
                 {"distance M1 M2 -o DIR", "is a directory"}},
                1, names, out);
  expect_errors({{"distance M1 -o OUT", "B"},
                 {"distance M1 M2 --samples -1 -o OUT", "from 0 to 100000000"},
                 {"distance M1 M2 --samples 99999999999999 -o OUT", "from 0 to 100000000"},
                 {"distance M1 M2 --samples many -o OUT", "many"},
                 {"distance M1 M2 --seed -1 -o OUT", "non-negative"},
                 {"distance M1 M2 --frobnicate -o OUT", "frobnicate"},
                 {"distance M1 M2 -o ''", "empty"},
                 {"distance M1 M2 -o M3", "first mesh"}},
                2, names, out);
  EXPECT_TRUE(fs::exists(mesh)) << "-o A leaves A alone";
}

}  // namespace

TEST_F(Cli, ApproximateWritesProjectionAndRemeshWithTheirErrors) {
  const std::string mesh = cube_off(), out = (dir_ / "out").string();
  const RunResult r =
      run("approximate " + mesh + " -k 6 -o " + out + " --quiet --faces 12 --error-samples 2000");
  ASSERT_EQ(r.code, 0) << r.err;
  const hvsa::Mesh projected = hvsa::read_mesh((fs::path(out) / "projected.ply").string());
  const hvsa::Mesh remeshed = hvsa::read_mesh((fs::path(out) / "remeshed.ply").string());
  EXPECT_EQ(projected.num_faces(), 48u);
  EXPECT_EQ(remeshed.num_faces(), 12u);  // a cube by its six planes: two triangles a side
  const auto report = nlohmann::json::parse(read_all(fs::path(out) / "report.json"));
  EXPECT_EQ(report["remeshed"]["triangles"], 12);
  EXPECT_EQ(report["remeshed"]["anchors"], 8);
  EXPECT_EQ(report["remeshed"]["target_reached"], true);
  for (const char* what : {"projected", "remeshed"}) {
    const auto& e = report[what]["error"];
    ASSERT_TRUE(e.is_object()) << what;
    EXPECT_LT(e["hausdorff"].get<double>(), 1e-9) << what << ": the cube is exact";
    EXPECT_LE(e["rms"].get<double>(), e["hausdorff"].get<double>() + 1e-15) << what;
    EXPECT_NEAR(e["diagonal"].get<double>(), std::sqrt(3.0), 1e-12);
  }
}

TEST_F(Cli, SimplifyReachesItsTarget) {
  const std::string mesh = (dir_ / "strip.off").string(), out = (dir_ / "coarse.ply").string();
  hvsa::test::write_off(mesh, hvsa::test::cylinder_strip(1.0, 3.0, 2.0, 40, 20));
  const RunResult r = run("simplify " + mesh + " --faces 100 -o " + out + " -q");
  ASSERT_EQ(r.code, 0) << r.err;
  const hvsa::Mesh coarse = hvsa::read_mesh(out);
  EXPECT_LE(coarse.num_faces(), 100u);
  EXPECT_GE(coarse.num_faces(), 97u);
}

TEST_F(Cli, SimplifyErrorsExitOneOrTwoWithOneLine) {
  const std::string mesh = cube_off(), out = (dir_ / "coarse.ply").string();
  const std::string obj = (dir_ / "coarse.obj").string(), missing = (dir_ / "missing.off").string();
  expect_errors({{"simplify MESH --faces 0 -o OUT", "--faces"},
                 {"simplify MESH -o OUT", "--faces"},
                 {"simplify MESH --faces 10 -o OBJ", "PLY"}},
                2, {{"MESH", mesh}, {"OUT", out}, {"OBJ", obj}}, out);
  EXPECT_FALSE(fs::exists(obj));
  expect_errors({{"simplify MISSING --faces 10 -o OUT", "missing.off"}}, 1,
                {{"MISSING", missing}, {"OUT", out}}, out);
}

namespace {

Eigen::Vector3d vec(const nlohmann::json& j) { return {j[0].get<double>(), j[1].get<double>(), j[2].get<double>()}; }

// The signed distance of README's table, written here from the formulas
// alone (not with the library's code).
double readme_distance(const nlohmann::json& proxy, const Eigen::Vector3d& x) {
  const auto& p = proxy["parameters"];
  const std::string type = proxy["type"];
  if (type == "cone") {
    const Eigen::Vector3d q = vec(p["apex"]), a = vec(p["axis"]);
    const double theta = p["half_angle"], h = a.dot(x - q), rho = ((x - q) - a * h).norm();
    if (h * std::cos(theta) + rho * std::sin(theta) >= 0) return rho * std::cos(theta) - h * std::sin(theta);
    return (x - q).norm();
  }
  const Eigen::Vector3d c = vec(p["center"]), a = vec(p["axis"]);
  const double R = p["major_radius"], r = p["minor_radius"], h = a.dot(x - c), rho = ((x - c) - a * h).norm();
  return std::hypot(rho - R, h) - r;
}

}  // namespace

// Cones and tori, asked for, come out in proxies.json with the parameters
// README lists, from which alone every distance is recomputed (to 1e-12 of
// the diagonal) at points on, above and below each region; the margin is in
// report.json.
TEST_F(Cli, ConesAndToriInProxiesJsonGiveEveryDistance) {
  struct Part {
    const char* name;
    hvsa::test::LabelledMesh shape;
    const char* type;
  };
  const std::vector<Part> parts = {{"chamfered", hvsa::test::chamfered_box(), "cone"},
                                   {"fillet", hvsa::test::cylinder_with_fillet(), "torus"}};
  for (const Part& part : parts) {
    const std::string mesh = (dir_ / (std::string(part.name) + ".off")).string();
    const std::string out = (dir_ / part.name).string();
    hvsa::test::write_off(mesh, part.shape.mesh);
    const RunResult r = run("approximate " + mesh + " -k " + std::to_string(part.shape.num_patches()) +
                            " --primitives plane,sphere,cylinder,cone,torus,blend --type-margin 0.3 --error-samples 2000 -q -o " + out);
    ASSERT_EQ(r.code, 0) << r.err;
    const auto report = nlohmann::json::parse(read_all(fs::path(out) / "report.json"));
    EXPECT_EQ(report["options"]["type_margin"].get<double>(), 0.3);
    EXPECT_EQ(report["options"]["primitives"].get<std::string>(), "plane,sphere,cylinder,cone,torus,blend");
    const auto proxies = nlohmann::json::parse(read_all(fs::path(out) / "proxies.json"));
    const hvsa::Mesh m = hvsa::read_mesh(mesh);
    const double diag = hvsa::bounding_box_diagonal(m);
    int found = 0;
    for (const auto& proxy : proxies["proxies"]) {
      const std::string type = proxy["type"];
      if (type != "cone" && type != "torus") continue;
      found += type == part.type;
      // The library's proxy from the same numbers.
      const auto& p = proxy["parameters"];
      const hvsa::Proxy lib = type == "cone"
                                  ? hvsa::Proxy(hvsa::Cone{vec(p["apex"]), vec(p["axis"]), p["half_angle"].get<double>()})
                                  : hvsa::Proxy(hvsa::Torus{vec(p["center"]), vec(p["axis"]), p["major_radius"].get<double>(),
                                                            p["minor_radius"].get<double>()});
      for (int f : proxy["faces"]) {
        const auto& t = m.triangles[f];
        const Eigen::Vector3d g = (m.positions[t[0]] + m.positions[t[1]] + m.positions[t[2]]) / 3;
        const Eigen::Vector3d n = (m.positions[t[1]] - m.positions[t[0]]).cross(m.positions[t[2]] - m.positions[t[0]]).normalized();
        for (double offset : {0.0, 0.05, -0.05}) {
          const Eigen::Vector3d x = g + offset * n;
          ASSERT_NEAR(readme_distance(proxy, x), hvsa::signed_distance(lib, x), 1e-12 * diag)
              << part.name << " " << type << " face " << f;
        }
      }
    }
    EXPECT_GE(found, 1) << part.name << ": no " << part.type << " in proxies.json";
  }
}

// -k auto --tolerance T: the smallest k that meets T. A cube needs its six
// sides: five planes leave one region over two sides, whose projection
// moves vertices by a sizeable part of the side; six fit exactly.
TEST_F(Cli, AutoKOnACubePicksSixPlanes) {
  const std::string mesh = cube_off();
  for (const char* measure : {"hausdorff", "rms"})
    for (const char* primitives : {"plane", "plane,sphere,cylinder,blend"}) {
      const fs::path out = dir_ / (std::string(measure) + primitives);
      const RunResult r = run("approximate " + mesh + " -k auto --tolerance 1e-6 --tolerance-measure " + measure +
                              " --primitives " + primitives + " --error-samples 20000 -o " + out.string());
      ASSERT_EQ(r.code, 0) << r.err;
      EXPECT_NE(r.err.find("[auto-k confirm] k 6"), std::string::npos) << r.err;
      const auto report = nlohmann::json::parse(read_all(out / "report.json"));
      const auto& t = report["tolerance"];
      EXPECT_EQ(report["options"]["k"], "auto");
      EXPECT_EQ(report["regions"], 6) << measure << " " << primitives;
      EXPECT_EQ(t["k"], 6);
      EXPECT_EQ(t["met"], true);
      EXPECT_EQ(t["measure"], measure);
      EXPECT_EQ(t["parameters"], 18) << "six planes of three parameters";
      EXPECT_LE(t["error"].get<double>(), 1e-6);
      // The confirmation is the measurement report.json gives.
      const std::string key = std::string(measure) + "_relative";
      EXPECT_EQ(t["error"].get<double>(), report["projected"]["error"][key].get<double>());
      ASSERT_GE(t["steps"].size(), 2u);
      EXPECT_EQ(t["steps"].front()["action"], "start");
      EXPECT_EQ(t["steps"].back()["action"], "confirm");
      EXPECT_EQ(t["steps"].back()["measurement"], "full");
      for (const auto& s : t["steps"]) {
        EXPECT_EQ(s["met"].get<bool>(), s["error"].get<double>() <= 1e-6) << s.dump();
        EXPECT_LE(s["k"].get<int>(), 500);
      }
    }
}

TEST_F(Cli, AutoKCapReachedExitsZeroAndSaysSo) {
  const std::string mesh = cube_off(), out = (dir_ / "out").string();
  const RunResult r = run("approximate " + mesh + " -k auto --tolerance 1e-6 --max-proxies 4 --primitives plane -o " + out);
  ASSERT_EQ(r.code, 0) << r.err;
  EXPECT_NE(r.err.find("not met within --max-proxies 4"), std::string::npos) << r.err;
  const auto report = nlohmann::json::parse(read_all(fs::path(out) / "report.json"));
  EXPECT_EQ(report["tolerance"]["met"], false);
  EXPECT_LE(report["regions"].get<int>(), 4);
  EXPECT_GT(report["tolerance"]["error"].get<double>(), 1e-6);
}

TEST_F(Cli, AutoKUsageErrorsExitTwoWithOneLine) {
  const std::string mesh = cube_off(), out = (dir_ / "out").string();
  expect_errors({{"approximate MESH -k auto -o OUT", "--tolerance"},
                 {"approximate MESH -k 6 --tolerance 0.01 -o OUT", "-k auto"},
                 {"approximate MESH -k 6 --max-proxies 9 -o OUT", "-k auto"},
                 {"approximate MESH -k auto --tolerance 0 -o OUT", "> 0"},
                 {"approximate MESH -k auto --tolerance nan -o OUT", "--tolerance"},
                 {"approximate MESH -k auto --tolerance 0.01 --tolerance-measure max -o OUT", "max"},
                 {"approximate MESH -k auto --tolerance 0.01 --max-proxies 0 -o OUT", "at least 1"},
                 {"approximate MESH -k automatic --tolerance 0.01 -o OUT", "automatic"}},
                2, {{"MESH", mesh}, {"OUT", out}}, out);
}
