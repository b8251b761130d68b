// The rule that ends a phase's single teleports once the kept ones no longer
// pay (vsa/pipeline.h, teleports_stopped_paying): the last 8 attempts must
// have lowered the energy by at least half an average region's energy, E / k.
#include <gtest/gtest.h>

#include <vector>

#include "vsa/pipeline.h"

namespace hvsa::detail {
namespace {

// Energies before each attempt: `start`, then each attempt lowers it by `gain`.
std::vector<double> steady_gains(double start, double gain, int attempts) {
  std::vector<double> e{start};
  for (int i = 0; i < attempts; ++i) e.push_back(e.back() - gain);
  return e;
}

TEST(TeleportPay, AStreakOfTinyGainsStopsAfterEightAttempts) {
  // k = 200, E ≈ 1: half a region is 0.0025; eight gains of 1e-4 are 0.0008.
  std::vector<double> e{1.0};
  for (int i = 0; i < 8; ++i) {
    EXPECT_FALSE(teleports_stopped_paying(e, 200)) << "after " << i << " attempts";
    e.push_back(e.back() - 1e-4);
  }
  EXPECT_TRUE(teleports_stopped_paying(e, 200)) << "eight attempts gained 8e-4 < 0.5 E / 200";
}

TEST(TeleportPay, GainsAboveHalfARegionGoOn) {
  // Eight gains of 4e-4 at k = 200: 0.0032 > 0.5 × 0.9968 / 200.
  EXPECT_FALSE(teleports_stopped_paying(steady_gains(1.0, 4e-4, 8), 200));
  EXPECT_FALSE(teleports_stopped_paying(steady_gains(1.0, 4e-4, 40), 200));
  // The same gains at k = 30 are below half a region (0.5 / 30 ≈ 0.0167 of E).
  EXPECT_TRUE(teleports_stopped_paying(steady_gains(1.0, 4e-4, 8), 30));
}

TEST(TeleportPay, OnlyTheLastEightAttemptsCount) {
  // A large early gain does not carry a later streak of failures.
  std::vector<double> e{1.0, 0.5};
  for (int i = 0; i < 8; ++i) e.push_back(0.5);  // eight failed attempts
  EXPECT_TRUE(teleports_stopped_paying(e, 10));
  // One attempt paying inside the window keeps the phase going.
  e.back() = 0.45;
  EXPECT_FALSE(teleports_stopped_paying(e, 10));
}

TEST(TeleportPay, ScaleFree) {
  for (double scale : {1e-9, 1.0, 1e9}) {
    EXPECT_TRUE(teleports_stopped_paying(steady_gains(scale, 1e-4 * scale, 8), 200)) << scale;
    EXPECT_FALSE(teleports_stopped_paying(steady_gains(scale, 4e-4 * scale, 8), 200)) << scale;
  }
}

TEST(TeleportPay, AnExactPartitionIsLeftToTheRuleOfThreeFailures) {
  // Energy 0 and no gain: the gain is not below 0, so the rule leaves it to
  // the three failures in a row (no division by zero, no NaN).
  EXPECT_FALSE(teleports_stopped_paying(std::vector<double>(9, 0.0), 5));
  EXPECT_FALSE(teleports_stopped_paying({}, 5));
  EXPECT_FALSE(teleports_stopped_paying(std::vector<double>(9, 1.0), 0));
}

}  // namespace
}  // namespace hvsa::detail
