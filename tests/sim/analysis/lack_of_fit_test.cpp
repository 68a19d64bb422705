// The lack-of-fit F test: the F distribution's tail against known values, a curve through the
// replicate means passes, a curve of the wrong shape is rejected, untestable data say so.

#include "sim/analysis/lack_of_fit.h"

#include <gtest/gtest.h>

#include <cmath>

namespace rubble::sim {
namespace {

TEST(LackOfFit, FDistributionTailMatchesTables) {
  // F(1, d2) is the square of Student's t: P(F ≥ t²) = two-sided P(|t| ≥ t).
  EXPECT_NEAR(fDistributionUpperTail(4.0, 1, 1e6), 2.0 * 0.5 * std::erfc(2.0 / std::sqrt(2.0)),
              1e-5);
  // F(2, d2): the tail is (1 + 2f/d2)^(-d2/2) exactly.
  for (double d2 : {3.0, 6.0, 20.0})
    for (double f : {0.5, 2.0, 10.9})
      EXPECT_NEAR(fDistributionUpperTail(f, 2, d2), std::pow(1.0 + 2.0 * f / d2, -d2 / 2.0), 1e-10);
  EXPECT_DOUBLE_EQ(fDistributionUpperTail(0.0, 3, 5), 1.0);
}

TEST(LackOfFit, RightShapePassesWrongShapeIsRejected) {
  // Three seeds at each of four x, scattered by ±0.01 about y = 1 - x/2.
  std::vector<double> x, y;
  const double noise[3] = {-0.01, 0.0, 0.012};
  for (double xv : {0.0, 0.3, 0.5, 0.8})
    for (double n : noise) {
      x.push_back(xv);
      y.push_back(1.0 - xv / 2.0 + n);
    }
  const LackOfFit good = lackOfFit(
      x, y, [](double v) { return 1.0 - v / 2.0; }, 1);
  ASSERT_TRUE(good.testable);
  EXPECT_EQ(good.levels, 4);
  EXPECT_EQ(good.points, 12);
  EXPECT_FALSE(good.rejected()) << good.f;
  const LackOfFit bad = lackOfFit(
      x, y, [](double v) { return 1.0 - v; }, 1);
  EXPECT_TRUE(bad.rejected()) << bad.f;
  // Without replicates there is no pure error: not testable, never rejected.
  const LackOfFit none = lackOfFit(
      {0.1, 0.2, 0.3}, {1, 2, 3}, [](double) { return 0.0; }, 1);
  EXPECT_FALSE(none.testable);
  EXPECT_FALSE(none.rejected());
}

}  // namespace
}  // namespace rubble::sim
