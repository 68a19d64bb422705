// The viewer's colour modes: values by difference between two frames, the live world's exact
// values, the shared scales and their titles.

#include "render/grain_values.h"

#include <gtest/gtest.h>

#include <numbers>

#include "test_snapshots.h"

namespace rubble::render {
namespace {

using testing::makeSnapshot;

TEST(GrainValues, NamesRoundTrip) {
  for (ColorBy m :
       {ColorBy::Size, ColorBy::Speed, ColorBy::Spin, ColorBy::Displacement, ColorBy::Population})
    EXPECT_EQ(parseColorBy(colorByName(m)), m);
  EXPECT_FALSE(parseColorBy("velocity"));
  EXPECT_FALSE(parseColorBy(""));
}

TEST(GrainValues, RatesAreDifferencesOverTheInterval) {
  auto a = makeSnapshot({{0, 0, 0.5, false, 0.1}, {2, 0, 1.0, true, 6.2}});
  auto b = a;
  b.frame.time = a.frame.time + 2.0;
  b.frame.x = {3, 2};  // grain 0 moved 5 m in 2 s
  b.frame.y = {4, 0};
  b.frame.angle = {0.5, 0.1};  // grain 1 wrapped past 2π: +0.183 rad, not −6.1
  const auto v = speedBetween(a.frame, b.frame);
  EXPECT_DOUBLE_EQ(v[0], 2.5);
  EXPECT_DOUBLE_EQ(v[1], 0.0);
  const auto w = spinBetween(a.frame, b.frame);
  EXPECT_NEAR(w[0], 0.2, 1e-12);
  EXPECT_NEAR(w[1], (0.1 + 2 * std::numbers::pi - 6.2) / 2.0, 1e-12);
  EXPECT_DOUBLE_EQ(displacementBetween(a.frame, b.frame)[0], 5.0);
}

TEST(GrainValues, ScalesAreSharedRoundAndTitled) {
  auto a = makeSnapshot({{0, 0, 0.5, false}, {2, 0, 1.0, true}});
  auto b = a;
  b.frame.time += 0.25;
  b.frame.x = {0.3, 2};  // 1.2 m/s
  auto c = a;
  c.frame.time = b.frame.time;
  c.frame.x = {0, 2.1};  // 0.4 m/s
  auto speed =
      grainValues(ColorBy::Speed, {{&b.model, &b.frame, &a.frame}, {&c.model, &c.frame, &a.frame}});
  ASSERT_TRUE(speed) << speed.error().message;
  ASSERT_EQ(speed->perPanel.size(), 2u);
  EXPECT_NEAR(speed->perPanel[0][0], 1.2, 1e-9);
  EXPECT_NEAR(speed->perPanel[1][1], 0.4, 1e-9);
  EXPECT_DOUBLE_EQ(speed->scale.lo, 0.0);
  EXPECT_DOUBLE_EQ(speed->scale.hi, 2.0);  // 1.2 rounded up
  EXPECT_EQ(speed->title, "speed\n[m/s]\nover\n0.25 s");
  // A live world's velocities are taken as they are, and say so.
  const std::vector<double> exact{0.03, 0.07}, spin{-0.3, 0.1};
  ValueInputs live{&a.model, &a.frame};
  live.speed = &exact;
  live.spin = &spin;
  auto s = grainValues(ColorBy::Speed, {live});
  ASSERT_TRUE(s);
  EXPECT_EQ(s->perPanel[0], exact);
  EXPECT_DOUBLE_EQ(s->scale.hi, 0.1);
  EXPECT_EQ(s->title, "speed\n[m/s]");
  auto w = grainValues(ColorBy::Spin, {live});
  ASSERT_TRUE(w);
  EXPECT_DOUBLE_EQ(w->scale.lo, -0.5);  // symmetric about 0: no rotation sits mid-map
  EXPECT_DOUBLE_EQ(w->scale.hi, 0.5);
  auto pop = grainValues(ColorBy::Population, {live});
  ASSERT_TRUE(pop);
  EXPECT_EQ(pop->perPanel[0], (std::vector<double>{0, 1}));
  // Two categories: the colour bar is two swatches, not a gradient from 0 to 1.
  EXPECT_EQ(pop->title, "population");
  ASSERT_EQ(pop->swatches.size(), 2u);
  EXPECT_EQ(pop->swatches[0].label, "large");
  EXPECT_DOUBLE_EQ(pop->swatches[0].value, 1.0);
  EXPECT_EQ(pop->swatches[1].label, "small");
  EXPECT_DOUBLE_EQ(pop->swatches[1].value, 0.0);
  EXPECT_TRUE(w->swatches.empty());
  EXPECT_TRUE(s->swatches.empty());
}

TEST(GrainValues, AFewOutliersDoNotSetTheScale) {
  // 200 grains at 0.01 m/s and one flung off at 3 m/s: the scale tops at 0.01 (the 99th
  // percentile), not 5.
  std::vector<testing::Grain> grains(201, {0, 0, 0.5, false});
  auto a = makeSnapshot(grains);
  std::vector<double> speed(201, 0.01);
  speed[7] = 3.0;
  ValueInputs live{&a.model, &a.frame};
  live.speed = &speed;
  auto v = grainValues(ColorBy::Speed, {live});
  ASSERT_TRUE(v);
  EXPECT_DOUBLE_EQ(v->scale.hi, 0.01);
  EXPECT_DOUBLE_EQ(v->perPanel[0][7], 3.0);  // the value itself is kept (it takes the end colour)
}

TEST(GrainValues, RefusesWhatItCannotCompute) {
  auto a = makeSnapshot({{0, 0, 0.5, false}});
  const auto rate = grainValues(ColorBy::Spin, {{&a.model, &a.frame}});
  ASSERT_FALSE(rate);
  EXPECT_NE(rate.error().message.find("two recorded frames"), std::string::npos);
  EXPECT_FALSE(grainValues(ColorBy::Displacement, {{&a.model, &a.frame}}));
  EXPECT_FALSE(grainValues(ColorBy::Size, {{&a.model, &a.frame}}));
}

TEST(GrainValues, RoundUpTakesTheNextNiceNumber) {
  EXPECT_DOUBLE_EQ(roundUp(1.2), 2.0);
  EXPECT_DOUBLE_EQ(roundUp(2.0), 2.0);
  EXPECT_DOUBLE_EQ(roundUp(0.021), 0.025);
  EXPECT_DOUBLE_EQ(roundUp(7.0), 10.0);
  EXPECT_DOUBLE_EQ(roundUp(0.0), 1.0);
}

}  // namespace
}  // namespace rubble::render
