// Figures: one view and one colour scale for all panels, labelled panels, clear errors.

#include "render/figure.h"

#include <gtest/gtest.h>

#include "test_snapshots.h"

namespace rubble::render {
namespace {

const std::string kAssets = RUBBLE_SOURCE_DIR "/assets";

TEST(Figure, PanelsShareOneViewAndOneColourScale) {
  auto map = Colormap::load(kDefaultColormap, kAssets);
  ASSERT_TRUE(map);
  // The same grain radius in two snapshots of different extents.
  const testing::TestPile a = testing::makeSnapshot({{0, 0, 0.5, false}, {2, 0, 1.0, true}});
  const testing::TestPile b = testing::makeSnapshot({{0, 0, 0.5, false}, {10, 0, 1.0, true}});
  FigureStyle style;
  style.panelSize = 200;
  auto list = buildFigure({a, b}, {"(a)", "(b)"}, *map, style);
  ASSERT_TRUE(list) << list.error().message;
  ASSERT_EQ(list->disks.size(), 4u);
  EXPECT_FLOAT_EQ(list->disks[0].r, list->disks[2].r);  // same scale in both panels
  EXPECT_EQ(toRgba8(list->disks[0].fill), toRgba8(list->disks[2].fill));
  // The view holds b's far grain: its right edge lies inside panel (b).
  const FigureLayout layout = layoutForPanelSize(2, 0, 200, true);
  const DiskItem& far = list->disks[3];
  EXPECT_LE(far.x + far.r, layout.panels[1].x + layout.panels[1].w);
  EXPECT_EQ(list->width, layout.width);
  int labels = 0;
  for (const TextItem& t : list->texts) labels += t.text == "(a)" || t.text == "(b)";
  EXPECT_EQ(labels, 2);
}

TEST(Figure, BadRequestsAreErrors) {
  auto map = Colormap::load(kDefaultColormap, kAssets);
  const testing::TestPile a = testing::paperExtremes();
  FigureStyle style;
  EXPECT_FALSE(buildFigure({}, {}, *map, style));
  auto wrong = buildFigure({a, a}, {"(a)"}, *map, style);
  ASSERT_FALSE(wrong);
  EXPECT_NE(wrong.error().message.find("2 panels got 1 labels"), std::string::npos);
  style.panelSize = 9000;
  auto huge = buildFigure({a, a, a}, {"", "", ""}, *map, style);
  ASSERT_FALSE(huge);
  EXPECT_NE(huge.error().message.find("larger than 16384"), std::string::npos);
}

TEST(Figure, RimOnlyWhenGrainsAreLargeEnough) {
  EXPECT_EQ(defaultDiskStyle(10.0).outlineWidth, 1.0f);
  EXPECT_EQ(defaultDiskStyle(1.0).outlineWidth, 0.0f);  // 100 000 grains at 1024 px
}

}  // namespace
}  // namespace rubble::render
