#include "sim/quake_schedule.h"

#include <gtest/gtest.h>

namespace rubble::sim {
namespace {

const QuakeSchedule kPaper(12.5, 1.25);

TEST(QuakeSchedule, FirstPeriodIsCollapseWithoutQuake) {
  EXPECT_EQ(kPaper.sign(0.0), 1.0);
  EXPECT_EQ(kPaper.sign(1.0), 1.0);  // [0, T_S] of period 0 is not a quake: N >= 1
  EXPECT_EQ(kPaper.sign(12.4), 1.0);
}

TEST(QuakeSchedule, FieldReversedOnClosedQuakeInterval) {
  EXPECT_EQ(kPaper.sign(12.5), -1.0);
  EXPECT_EQ(kPaper.sign(13.0), -1.0);
  EXPECT_EQ(kPaper.sign(13.75), -1.0);
  EXPECT_EQ(kPaper.sign(13.76), 1.0);
  EXPECT_EQ(kPaper.sign(25.0 + 0.5), -1.0);
  EXPECT_EQ(kPaper.sign(1000 * 12.5 + 0.1), -1.0);
}

TEST(QuakeSchedule, MeanSignIntegratesTheStepFunction) {
  EXPECT_DOUBLE_EQ(kPaper.meanSign(0.0, 12.5), 1.0);
  EXPECT_DOUBLE_EQ(kPaper.meanSign(12.5, 13.75), -1.0);
  // Half a step before and half after the quake start: mean 0.
  EXPECT_NEAR(kPaper.meanSign(12.5 - 0.001, 12.5 + 0.001), 0.0, 1e-9);
  // One whole period from a quake start: (T - 2 T_S)/T.
  EXPECT_NEAR(kPaper.meanSign(12.5, 25.0), (12.5 - 2.5) / 12.5, 1e-12);
  // A window over quake 1 (1.25 s inside) and the first 1 s of quake 2.
  EXPECT_NEAR(kPaper.meanSign(12.0, 26.0), (14.0 - 2 * 2.25) / 14.0, 1e-12);
}

TEST(QuakeSchedule, NoQuakeWhenDurationIsZero) {
  const QuakeSchedule none(12.5, 0.0);
  EXPECT_DOUBLE_EQ(none.meanSign(12.0, 13.0), 1.0);
}

}  // namespace
}  // namespace rubble::sim
