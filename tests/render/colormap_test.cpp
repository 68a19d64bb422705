// Colormap tables: parsing and its errors, linear sampling between stops, the shipped maps.

#include "render/colormap.h"

#include <gtest/gtest.h>

namespace rubble::render {
namespace {

const std::string kAssets = RUBBLE_SOURCE_DIR "/assets";

TEST(Colormap, SamplesLinearlyBetweenStops) {
  auto map =
      Colormap::parse("kind sequential\n0 0 0 0\n0.5 1 0 0.5  # comment\n1 1 1 1\n", "t.txt");
  ASSERT_TRUE(map) << map.error().message;
  EXPECT_EQ(map->name(), "t");
  EXPECT_EQ(map->kind(), ColormapKind::Sequential);
  EXPECT_FLOAT_EQ(map->sample(0.0).r, 0.0f);
  EXPECT_FLOAT_EQ(map->sample(0.25).r, 0.5f);
  EXPECT_FLOAT_EQ(map->sample(0.25).b, 0.25f);
  EXPECT_FLOAT_EQ(map->sample(0.5).g, 0.0f);
  EXPECT_FLOAT_EQ(map->sample(0.75).g, 0.5f);
  EXPECT_FLOAT_EQ(map->sample(1.0).g, 1.0f);
  EXPECT_FLOAT_EQ(map->sample(-3.0).r, 0.0f);  // clamped
  EXPECT_FLOAT_EQ(map->sample(7.0).b, 1.0f);
}

TEST(Colormap, BadTablesNameTheLine) {
  struct Case {
    const char* text;
    const char* expect;
  } cases[] = {
      {"0 0 0 0\n1 1 1 1\n", "no 'kind"},
      {"kind rainbow\n", "kind 'rainbow'"},
      {"kind diverging\n0 0 0 0\n0 1 1 1\n1 1 1 1\n", "t.txt:3: position"},
      {"kind diverging\n0 0 0 2\n1 1 1 1\n", "t.txt:2: colour component"},
      {"kind diverging\n0 0 0\n1 1 1 1\n", "four numbers"},
      {"kind diverging\n0.1 0 0 0\n1 1 1 1\n", "first at t = 0"},
  };
  for (const Case& c : cases) {
    auto map = Colormap::parse(c.text, "t.txt");
    ASSERT_FALSE(map) << c.text;
    EXPECT_NE(map.error().message.find(c.expect), std::string::npos) << map.error().message;
  }
}

TEST(Colormap, TheDefaultIsRedForSmallAndBlueForLarge) {
  auto map = Colormap::load(kDefaultColormap, kAssets);
  ASSERT_TRUE(map) << map.error().message;
  EXPECT_EQ(map->kind(), ColormapKind::Diverging);
  const Color small = map->sample(0.0), large = map->sample(1.0), mid = map->sample(0.5);
  EXPECT_GT(small.r, 2 * small.b);
  EXPECT_GT(large.b, 2 * large.r);
  // Moreland's cool-warm midpoint is a light neutral grey, 221/255.
  EXPECT_NEAR(mid.r, 221.0f / 255.0f, 0.01f);
  EXPECT_NEAR(mid.r, mid.b, 0.01f);
}

TEST(Colormap, EveryShippedMapLoadsAndUnknownNamesListThem) {
  const auto names = Colormap::available(kAssets);
  EXPECT_GE(names.size(), 3u);
  for (const auto& n : names) EXPECT_TRUE(Colormap::load(n, kAssets)) << n;
  auto missing = Colormap::load("jet", kAssets);
  ASSERT_FALSE(missing);
  EXPECT_NE(missing.error().message.find("available: cubehelix, grey, redblue"), std::string::npos)
      << missing.error().message;
}

TEST(ColorScale, MapsTheRadiusRangeOntoTheUnitInterval) {
  const ColorScale s{0.2, 1.2};
  EXPECT_DOUBLE_EQ(s.unit(0.2), 0.0);
  EXPECT_DOUBLE_EQ(s.unit(0.7), 0.5);
  EXPECT_DOUBLE_EQ(s.unit(1.2), 1.0);
  EXPECT_DOUBLE_EQ(s.unit(5.0), 1.0);
}

}  // namespace
}  // namespace rubble::render
