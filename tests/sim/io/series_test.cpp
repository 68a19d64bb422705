#include "sim/analysis/series.h"

#include <gtest/gtest.h>

#include <cmath>

#include "../test_worlds.h"
#include "sim/io/series_csv.h"

namespace rubble::sim {
namespace {

TEST(Series, DisplacementsOfAKnownMove) {
  GrainModel m;
  m.add(1.0, true, 1.0, 1.0);
  m.add(0.5, false, 1.0, 1.0);
  m.add(0.5, false, 1.0, 1.0);
  GrainState now;
  now.resize(3);
  now.x = {10.0, -10.0, 0.0};
  now.y = {0.0, 0.0, 10.0};
  GrainState before = now;
  before.x[0] -= 3.0;  // large grain moved 3
  before.y[1] += 4.0;  // small grain moved 4
  before.x[2] += 0.6;  // small grain moved 1 (0.6, 0.8)
  before.y[2] += 0.8;
  SceneDef scene = testing::contactOnlyScene();
  auto w = testing::makeWorld(scene, m, now);
  const SeriesRow r = observePeriodEnd(*w, &before);
  EXPECT_DOUBLE_EQ(r.dLarge, 3.0);
  EXPECT_DOUBLE_EQ(r.dSmall, 2.5);
  EXPECT_DOUBLE_EQ(r.dAll, 8.0 / 3.0);
  const SeriesRow first = observePeriodEnd(*w, nullptr);
  EXPECT_EQ(first.dAll, 0.0);
}

TEST(Series, CsvRoundTrip) {
  SeriesRow a;
  a.quake = 0;  // a series counts quakes from 0, one row each
  a.time = 100.0;
  a.psi = 1.0123456789012345;
  a.bigPsi = 0.3;
  a.contacts = 1234;
  a.modes[3] = 0.25;
  a.lobes = 4;
  SeriesRow b = a;
  b.quake = 1;
  const std::string text = seriesHeader() + formatSeriesRow(a) + formatSeriesRow(b);
  auto rows = parseSeriesCsv(text, "s.csv");
  ASSERT_TRUE(rows) << rows.error().message;
  ASSERT_EQ(rows->size(), 2u);
  EXPECT_EQ((*rows)[0].psi, a.psi);
  EXPECT_EQ((*rows)[0].contacts, 1234);
  EXPECT_EQ((*rows)[0].modes[3], 0.25);
  EXPECT_EQ((*rows)[1].quake, 1);
  EXPECT_EQ((*rows)[1].lobes, 4);
}

TEST(Series, BadCsvIsAnErrorWithLine) {
  auto r = parseSeriesCsv("quake,psi\n0,1.0\n1,abc\n", "s.csv");
  ASSERT_FALSE(r);
  EXPECT_NE(r.error().message.find("s.csv:3"), std::string::npos) << r.error().message;
  EXPECT_FALSE(parseSeriesCsv("time,psi\n", "s.csv"));
  EXPECT_FALSE(parseSeriesCsv("quake,psi\n0\n", "s.csv"));
}

}  // namespace
}  // namespace rubble::sim
