#include "sim/analysis/series.h"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <fstream>
#include <string>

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

// lastSeriesQuake reads only the file's tail: the last complete row's quake, a row cut short by a
// writer skipped, nothing for a missing file or a header alone; rows written by formatSeriesRow,
// over more than the tail it reads.
TEST(Series, LastQuakeOfAFileBeingWritten) {
  const std::string path = ::testing::TempDir() + "last_quake_series.csv";
  auto write = [&](const std::string& text) { std::ofstream(path, std::ios::binary) << text; };
  std::remove(path.c_str());
  EXPECT_FALSE(lastSeriesQuake(path));
  write(seriesHeader());
  EXPECT_FALSE(lastSeriesQuake(path));
  std::string text = seriesHeader();
  SeriesRow row;
  for (int q = 0; q <= 400; ++q) {
    row.quake = q;
    row.time = 12.5 * (q + 1);
    text += formatSeriesRow(row);
  }
  ASSERT_GT(text.size(), 8192u);  // more than the tail it reads
  write(text);
  EXPECT_EQ(lastSeriesQuake(path), 400);
  write(text + "401,5025.0,0.3");  // quake 401 being written
  EXPECT_EQ(lastSeriesQuake(path), 400);
  write(seriesHeader() + "0,12.5\n7,");
  EXPECT_EQ(lastSeriesQuake(path), 0);
  write("quake\nseven,1\n");
  EXPECT_FALSE(lastSeriesQuake(path));
  EXPECT_FALSE(lastSeriesQuake(::testing::TempDir()));  // a directory
  std::remove(path.c_str());
}

}  // namespace
}  // namespace rubble::sim
