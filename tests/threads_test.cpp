// --threads N changes the time, never the results: every output file of
// `hvsa approximate` (report.json less its seconds) is byte for byte the same
// at 1, 2, 3 and 8 threads. A parallel reduction in an order that depends on
// the scheduling, or a race, would change the last bits of some energy and
// from there the labels.
#include <gtest/gtest.h>

#include <filesystem>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "support/cli_run.h"
#include "support/meshes.h"

namespace fs = std::filesystem;

namespace {

using hvsa::test::read_all;

const char* const kOutputs[] = {"labels.txt", "proxies.json", "segmentation.ply",
                                "projected.ply", "remeshed.ply", "primitives.step", "report.json"};

// Timings are the only part of report.json allowed to differ: every key
// named "seconds", at any depth.
void strip_seconds(nlohmann::json& j) {
  if (j.is_object()) {
    j.erase("seconds");
    for (auto& [key, value] : j.items()) strip_seconds(value);
  } else if (j.is_array()) {
    for (auto& value : j) strip_seconds(value);
  }
}

class Threads : public hvsa::test::CliTest {
 protected:
  // Runs the same command at each thread count and compares with the first.
  void expect_same_outputs(const std::string& mesh_name, const std::string& options) {
    const std::string mesh = hvsa::test::find_mesh(mesh_name);
    ASSERT_FALSE(mesh.empty()) << mesh_name << " not found in " << hvsa::test::mesh_search_path();
    std::vector<std::string> first;
    for (int threads : {1, 2, 3, 8}) {
      const fs::path out = dir_ / ("t" + std::to_string(threads));
      const auto r = run("approximate " + mesh + " " + options + " --quiet --threads " +
                         std::to_string(threads) + " -o " + out.string());
      ASSERT_EQ(r.code, 0) << r.err;
      std::vector<std::string> files;
      for (const char* name : kOutputs) {
        std::string text = read_all(out / name);
        ASSERT_FALSE(text.empty()) << name;
        if (std::string(name) == "report.json") {
          auto report = nlohmann::json::parse(text);
          EXPECT_EQ(report["seconds"]["threads"].get<int>(), threads);
          strip_seconds(report);
          text = report.dump(1);
        }
        files.push_back(std::move(text));
      }
      if (first.empty()) {
        first = std::move(files);
        continue;
      }
      for (std::size_t i = 0; i < first.size(); ++i)
        EXPECT_TRUE(files[i] == first[i]) << kOutputs[i] << " differs at " << threads
                                          << " threads from 1 thread";
    }
  }
};

// Every phase: planes, spheres+cylinders, blends, teleports, the remesh with
// its parallel collapse costs and fitting, and the parallel error measure.
TEST_F(Threads, FandiskHybridOutputsAreTheSameAtAnyThreadCount) {
  expect_same_outputs("fandisk.off", "-k 24 --error-samples 20000");
}

TEST_F(Threads, SharkL2OutputsAreTheSameAtAnyThreadCount) {
  expect_same_outputs("mech-holes-shark.off", "-k 30 --metric l2 --teleport-batch 4 --error-samples 20000");
}

TEST(ThreadsOption, RejectsANegativeCount) {
  const std::string cmd = std::string(HVSA_CLI) + " approximate x.off -k 2 -o /tmp/never --threads -1 2>/dev/null";
  const int status = std::system(cmd.c_str());
  ASSERT_TRUE(WIFEXITED(status));
  EXPECT_EQ(WEXITSTATUS(status), 2);
}

}  // namespace

namespace {
// -k auto: the search (splits, merges, fast measurements) as well.
TEST_F(Threads, FandiskAutoKOutputsAreTheSameAtAnyThreadCount) {
  expect_same_outputs("fandisk.off", "-k auto --tolerance 0.01 --error-samples 20000");
}
}  // namespace
