// Scene building without a GL context: world-to-pixel mapping, colours from the colormap
// definition, marks, chains, overlays and the colour bar.

#include "render/scene_builder.h"

#include <gtest/gtest.h>

#include <cmath>

#include "test_snapshots.h"

namespace rubble::render {
namespace {

const std::string kAssets = RUBBLE_SOURCE_DIR "/assets";

Colormap defaultMap() {
  auto map = Colormap::load(kDefaultColormap, kAssets);
  EXPECT_TRUE(map) << map.error().message;
  return *map;
}

TEST(SceneBuilder, MapsTheWorldIntoThePanelWithYUp) {
  const PanelMapping map{{100, 50, 400, 400}, {0.0, 0.0, 20.0}};
  EXPECT_DOUBLE_EQ(map.scale(), 10.0);
  EXPECT_FLOAT_EQ(map.px(0.0), 300.0f);  // O at the panel centre
  EXPECT_FLOAT_EQ(map.py(0.0), 250.0f);
  EXPECT_FLOAT_EQ(map.px(20.0), 500.0f);  // the window's right edge
  EXPECT_FLOAT_EQ(map.py(5.0), 200.0f);   // world up is image up
}

TEST(SceneBuilder, FitViewHoldsEveryGrain) {
  const testing::TestPile s = testing::makeSnapshot({{-8, 1, 0.5, false}, {3, 9, 1.2, true}});
  const View v = fitView({s}, 0.0);
  EXPECT_DOUBLE_EQ(v.halfWidth, 10.2);  // 9 + 1.2
  EXPECT_DOUBLE_EQ(fitView({s}, 0.1).halfWidth, 10.2 * 1.1);
}

TEST(SceneBuilder, RadiusScaleCentresDivergingMapsOnThePopulationGap) {
  const testing::TestPile s = testing::paperExtremes();
  const ColorScale d = radiusScale(ColormapKind::Diverging, {&s.model});
  EXPECT_DOUBLE_EQ(d.lo, 0.2);  // centre (0.6 + 0.8) / 2 = 0.7, half-width 1.2 - 0.7
  EXPECT_DOUBLE_EQ(d.hi, 1.2);
  EXPECT_LT(d.unit(0.6), 0.5);  // every small grain on the red side
  EXPECT_GT(d.unit(0.8), 0.5);  // every large grain on the blue side
  // The bar shows the radii there are, 0.4 to 1.2, not the map's reach down to 0.2.
  EXPECT_DOUBLE_EQ(d.barLo(), 0.4);
  EXPECT_DOUBLE_EQ(d.barHi(), 1.2);
  const ColorScale q = radiusScale(ColormapKind::Sequential, {&s.model});
  EXPECT_DOUBLE_EQ(q.lo, 0.4);
  EXPECT_DOUBLE_EQ(q.hi, 1.2);
}

TEST(SceneBuilder, GrainsTakeTheirColormapColourSizeAndMark) {
  const Colormap cm = defaultMap();
  testing::TestPile s = testing::paperExtremes();
  s.frame.angle = {0.0, M_PI / 2, 1.0, -2.0};
  const PanelMapping map{{0, 0, 200, 200}, {0, 0, 5}};
  const ColorScale scale{0.2, 1.2};
  DrawList list;
  PanelStyle style;
  style.marks = true;
  addGrains(list, s, map, cm, scale, style);
  ASSERT_EQ(list.disks.size(), 4u);
  for (std::size_t i = 0; i < 4; ++i) {
    const DiskItem& d = list.disks[i];
    EXPECT_EQ(toRgba8(d.fill), toRgba8(cm.sample((s.model.radius[i] - 0.2) / 1.0))) << i;
    EXPECT_FLOAT_EQ(d.r, static_cast<float>(s.model.radius[i] * 20.0));
    EXPECT_FLOAT_EQ(d.x, map.px(s.frame.x[i]));
    EXPECT_TRUE(d.mark);
    // World counter-clockwise is image clockwise (y down): the mark of angle π/2 points up.
    EXPECT_FLOAT_EQ(d.markAngle, -static_cast<float>(s.frame.angle[i]));
  }
  EXPECT_LT(std::sin(list.disks[1].markAngle), -0.99f);
  const Color smallest = list.disks[0].fill, largest = list.disks[3].fill;
  EXPECT_GT(smallest.r, smallest.b);  // paper look: small red
  EXPECT_GT(largest.b, largest.r);    // large blue
}

TEST(SceneBuilder, ForceChainsScaleWithTheNormalForce) {
  testing::TestPile s = testing::makeSnapshot(
      {{0, 0, 0.5, false}, {1, 0, 0.5, false}, {2, 0, 0.5, false}, {3, 0, 0.5, false}});
  const PanelMapping map{{0, 0, 100, 100}, {0, 0, 5}};  // 10 px per metre
  PanelStyle style;
  style.chains = true;
  DrawList none;
  addForceChains(none, s, map, style);
  EXPECT_TRUE(none.lines.empty());  // no contacts recorded: nothing drawn
  s.frame.hasContacts = true;
  s.frame.contacts = {{0, 1, 1.0}, {1, 2, 3.0}, {2, 3, 0.0}};  // mean of the pushing ones: 2
  DrawList list;
  addForceChains(list, s, map, style);
  ASSERT_EQ(list.lines.size(), 2u);  // f_n = 0 is no chain
  EXPECT_FLOAT_EQ(list.lines[0].x0, map.px(0));
  EXPECT_FLOAT_EQ(list.lines[0].x1, map.px(1));
  EXPECT_NEAR(list.lines[1].halfWidth / list.lines[0].halfWidth, 3.0, 1e-6);
  EXPECT_NEAR(list.lines[0].halfWidth, style.chainWidth * 0.5 * 10.0 * 0.5, 1e-6);
  // With chains the grains fade towards the background.
  DrawList grains;
  addGrains(grains, s, map, defaultMap(), {0.2, 1.2}, style);
  const Color plain = defaultMap().sample(0.3);
  EXPECT_GT(grains.disks[0].fill.g, plain.g);
}

TEST(SceneBuilder, OverlaysSayQuakeTimePsiSceneAndBackend) {
  testing::TestPile s = testing::paperExtremes();
  EXPECT_EQ(quakeLabel(s.frame), "quake 500");
  EXPECT_EQ(timeLabel(s.frame), "t = 6262.5 s");
  EXPECT_EQ(psiLabel(s.frame), "Ψ = 0.418");
  EXPECT_EQ(sourceLabel(s.model), "reference · soft");
  DrawList list;
  addOverlays(list, s, {0, 0, 600, 600}, "(b)", PanelStyle{});
  std::vector<std::string> texts;
  for (const auto& t : list.texts) texts.push_back(t.text);
  EXPECT_EQ(texts, (std::vector<std::string>{"(b)", "quake 500", "t = 6262.5 s", "reference · soft",
                                             "Ψ = 0.418"}));
  EXPECT_TRUE(list.texts[0].bold);
  // During a quake the frame says so; without overlays only the label remains.
  s.frame.periodEnd = false;
  s.frame.time = 12.5 * 500 + 0.6;
  DrawList shaking;
  addOverlays(shaking, s, {0, 0, 600, 600}, "", PanelStyle{});
  bool said = false;
  for (const auto& t : shaking.texts) said = said || t.text == "shaking";
  EXPECT_TRUE(said);
  PanelStyle quiet;
  quiet.overlays = false;
  DrawList bare;
  addOverlays(bare, s, {0, 0, 600, 600}, "(a)", quiet);
  ASSERT_EQ(bare.texts.size(), 1u);
  EXPECT_EQ(bare.texts[0].text, "(a)");
}

TEST(SceneBuilder, ColourBarIsTheColormapUpwards) {
  const Colormap cm = defaultMap();
  DrawList list;
  addColorBar(list, {600, 0, 100, 400}, cm, {0.2, 1.2}, PanelStyle{});
  // One gradient per interval between stops, from 15 % to 85 % of the strip height (y = 340
  // at t = 0 up to y = 60 at t = 1), each starting where the previous one ends.
  const auto& stops = cm.stops();
  ASSERT_GT(list.lines.size(), stops.size() - 1);
  for (std::size_t k = 0; k + 1 < stops.size(); ++k) {
    const LineItem& g = list.lines[k];
    EXPECT_TRUE(g.gradient);
    EXPECT_FLOAT_EQ(g.y0, 340.0f - 280.0f * static_cast<float>(stops[k].t));
    EXPECT_FLOAT_EQ(g.y1, 340.0f - 280.0f * static_cast<float>(stops[k + 1].t));
    EXPECT_EQ(toRgba8(g.color), toRgba8(stops[k].color));
    EXPECT_EQ(toRgba8(g.endColor), toRgba8(stops[k + 1].color));
    if (k > 0) {
      EXPECT_EQ(g.y0, list.lines[k - 1].y1);
    }
  }
  EXPECT_FLOAT_EQ(list.lines[0].y0, 340.0f);
  EXPECT_FLOAT_EQ(list.lines[stops.size() - 2].y1, 60.0f);
  std::vector<std::string> ticks;
  for (const auto& t : list.texts) ticks.push_back(t.text);
  EXPECT_EQ(ticks, (std::vector<std::string>{"0.2", "0.4", "0.6", "0.8", "1.0", "1.2", "radius"}));
}

TEST(SceneBuilder, ColourBarShowsOnlyTheRadiiThereAre) {
  // The paper's diverging scale reaches down to 0.2 so that its middle sits in the gap at 0.7;
  // the bar shows 0.4 .. 1.2: its bottom row has the colour of t = 0.2, its top of t = 1.
  const Colormap cm = defaultMap();
  ColorScale scale{0.2, 1.2, 0.4, 1.2};
  DrawList list;
  addColorBar(list, {600, 0, 100, 400}, cm, scale, PanelStyle{}, "radius [m]");
  EXPECT_FLOAT_EQ(list.lines[0].y0, 340.0f);
  EXPECT_EQ(toRgba8(list.lines[0].color), toRgba8(cm.sample(0.2)));
  std::size_t last = 0;
  while (last + 1 < list.lines.size() && list.lines[last + 1].gradient) ++last;
  EXPECT_FLOAT_EQ(list.lines[last].y1, 60.0f);
  EXPECT_EQ(toRgba8(list.lines[last].endColor), toRgba8(cm.sample(1.0)));
  std::vector<std::string> ticks;
  for (const auto& t : list.texts) ticks.push_back(t.text);
  EXPECT_EQ(ticks, (std::vector<std::string>{"0.4", "0.6", "0.8", "1.0", "1.2", "radius [m]"}));
  // A title of several lines stacks upwards, the last line nearest the bar.
  DrawList two;
  addColorBar(two, {600, 0, 100, 400}, cm, scale, PanelStyle{}, "speed [m/s]\nover 1 s");
  ASSERT_GE(two.texts.size(), 2u);
  const TextItem& upper = two.texts[two.texts.size() - 2];
  const TextItem& lower = two.texts.back();
  EXPECT_EQ(upper.text, "speed [m/s]");
  EXPECT_EQ(lower.text, "over 1 s");
  EXPECT_LT(upper.y, lower.y);
  // The middle tick (0.8) sits where its colour is: 0.8 is t = 0.6, half-way up 0.2 .. 1.
  for (const auto& t : list.texts) {
    if (t.text == "0.8") {
      EXPECT_NEAR(t.y, 340.0f - 280.0f * 0.5f, 0.5f);
    }
  }
}

TEST(SceneBuilder, ACategoricalColourBarIsOneSwatchPerCategory) {
  // The population (large 1, small 0) is two categories, not a continuum: two framed squares in
  // the grains' own colours, large above small, each named beside it; no gradient, no ticks.
  const Colormap cm = defaultMap();
  const ColorScale scale{0.0, 1.0};
  DrawList list;
  addColorBar(list, {600, 0, 100, 400}, cm, scale, PanelStyle{}, "population",
              {{1.0, "large"}, {0.0, "small"}});
  const Rgba8 large = toRgba8(cm.sample(scale.unit(1.0)));
  const Rgba8 small = toRgba8(cm.sample(scale.unit(0.0)));
  ASSERT_NE(large, small);
  const LineItem* swatch[2] = {nullptr, nullptr};
  for (const LineItem& l : list.lines) {
    EXPECT_FALSE(l.gradient);
    const Rgba8 c = toRgba8(l.color);
    for (int k = 0; k < 2; ++k)
      if (c == (k == 0 ? large : small)) {
        EXPECT_EQ(swatch[k], nullptr) << "one rectangle per category";
        swatch[k] = &l;
      }
  }
  ASSERT_NE(swatch[0], nullptr);
  ASSERT_NE(swatch[1], nullptr);
  for (const LineItem* s : swatch) {
    EXPECT_FLOAT_EQ(s->x1 - s->x0, 2.0f * s->halfWidth);  // square
    EXPECT_GE(s->x0, 600.0f);
    EXPECT_LE(s->x1, 700.0f);
  }
  EXPECT_FLOAT_EQ(swatch[0]->y0, 60.0f + swatch[0]->halfWidth);  // from the bar's top down
  EXPECT_LT(swatch[0]->y0 + swatch[0]->halfWidth, swatch[1]->y0 - swatch[1]->halfWidth);
  std::vector<std::string> texts;
  for (const auto& t : list.texts) texts.push_back(t.text);
  EXPECT_EQ(texts, (std::vector<std::string>{"large", "small", "population"}));
  for (int k = 0; k < 2; ++k) {
    const TextItem& label = list.texts[static_cast<std::size_t>(k)];
    EXPECT_FLOAT_EQ(label.y, swatch[k]->y0);  // at the swatch's middle row
    EXPECT_GT(label.x, swatch[k]->x1);
    EXPECT_EQ(label.anchor, TextAnchor::MiddleLeft);
  }
  EXPECT_LT(list.texts[2].y, swatch[0]->y0 - swatch[0]->halfWidth);  // the title above
}

TEST(SceneBuilder, TicksAndLetters) {
  const auto t = colorBarTicks(0.2, 1.2);
  ASSERT_EQ(t.size(), 6u);
  EXPECT_NEAR(t.front(), 0.2, 1e-12);
  EXPECT_NEAR(t.back(), 1.2, 1e-12);
  EXPECT_EQ(colorBarTicks(0.0, 100.0).size(), 6u);    // 0, 20, …, 100
  const auto nearly = colorBarTicks(0.2003, 1.1998);  // float32 radii of the paper's range
  ASSERT_EQ(nearly.size(), 6u);
  EXPECT_NEAR(nearly.front(), 0.2, 1e-12);
  EXPECT_NEAR(nearly.back(), 1.2, 1e-12);
  EXPECT_EQ(panelLetter(0), "(a)");
  EXPECT_EQ(panelLetter(3), "(d)");
  EXPECT_EQ(panelLetter(26), "(aa)");
}

}  // namespace
}  // namespace rubble::render
