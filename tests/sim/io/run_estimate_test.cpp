// The cost estimate of a run (sim/io/run_estimate.h) on the case, 10^7 grains, and its
// parts against the formats they estimate.

#include "sim/io/run_estimate.h"

#include <gtest/gtest.h>

#include "sim/io/trajectory.h"
#include "sim/world.h"

namespace rubble::sim {
namespace {

SceneDef grains(int n) {
  SceneDef s;
  s.grains.nLarge = n / 5;
  s.grains.nSmall = n - n / 5;
  return s;
}

TEST(RunEstimate, TenMillionGrainsNeedGigabytesAndDays) {
  FramePlan plan;  // period-end frames only
  const RunEstimate e = estimateRun(grains(10000000), 50, plan);
  EXPECT_EQ(e.grains, 10000000);
  EXPECT_EQ(e.steps, 51 * 25000);  // periods 0..50 of T / dt = 12.5 / 5e-4 steps
  EXPECT_GT(e.memoryBytes, 5'000'000'000u);
  EXPECT_LT(e.memoryBytes, 8'000'000'000u);
  EXPECT_EQ(e.frameBytes, trajectoryFrameBytes(10000000, 0));  // 60 MB: 6 bytes per grain
  EXPECT_EQ(e.trajectoryBytes, 51 * e.frameBytes + 1000 + 5 * 10000000u);
  EXPECT_GT(e.seconds(), 86400.0);
  EXPECT_NE(e.text().find("60 MB per frame"), std::string::npos) << e.text();
}

TEST(RunEstimate, AResumeCountsOnlyWhatIsLeft) {
  FramePlan plan;
  const RunEstimate all = estimateRun(grains(1000), 100, plan);
  const RunEstimate rest = estimateRun(grains(1000), 100, plan, 61);  // rows 0..60 done
  EXPECT_EQ(all.steps, 101 * 25000);
  EXPECT_EQ(rest.steps, 40 * 25000);
  EXPECT_EQ(rest.trajectoryBytes, 40 * rest.frameBytes);
}

TEST(RunEstimate, SlowMotionAndContactsAddFrames) {
  FramePlan plan;
  plan.quakes = {3, 4};
  plan.everySeconds = 0.05;  // 100 steps: 250 frames per quake of 25 000 steps
  const RunEstimate e = estimateRun(grains(1000), 10, plan);
  EXPECT_EQ(e.trajectoryBytes, (11 + 2 * 250) * e.frameBytes + 1000 + 5 * 1000);
  plan.contacts = true;
  EXPECT_GT(estimateRun(grains(1000), 10, plan).frameBytes, e.frameBytes + 12 * 1000);
  plan.enabled = false;
  EXPECT_EQ(estimateRun(grains(1000), 10, plan).trajectoryBytes, 0u);
}

TEST(RunEstimate, ARunThatDoesNotFitSaysWhyAndHowToForceIt) {
  const RunEstimate e = estimateRun(grains(10000000), 50, FramePlan{});
  MachineLimits small;
  small.memoryBytes = 2'000'000'000;
  small.memorySource = "test";
  small.diskBytes = 1'000'000'000;
  small.fileBytes = 100'000'000;
  const std::string why = whyItDoesNotFit(e, small);
  EXPECT_NE(why.find("needs ~6.1 GB of memory and 2.0 GB is available (test)"), std::string::npos)
      << why;
  EXPECT_NE(why.find("the disk has 1.0 GB free"), std::string::npos) << why;
  EXPECT_NE(why.find("trajectory.bin would reach"), std::string::npos) << why;
  EXPECT_NE(why.find("--force"), std::string::npos) << why;
  MachineLimits big{UINT64_MAX, UINT64_MAX, UINT64_MAX, "test"};
  EXPECT_EQ(whyItDoesNotFit(e, big), "");
}

TEST(RunEstimate, TheMachineIsProbed) {
  const MachineLimits m = probeMachine("/no/such/dir/below/tmp");  // the nearest parent: /
  EXPECT_GT(m.memoryBytes, 0u);
  EXPECT_GT(m.diskBytes, 0u);
  EXPECT_FALSE(m.memorySource.empty());
}

}  // namespace
}  // namespace rubble::sim
