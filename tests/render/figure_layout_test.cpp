// Figure layout: grids of square panels that neither overlap nor leave the image, and the
// colour-bar strip to their right.

#include "render/figure_layout.h"

#include <gtest/gtest.h>

namespace rubble::render {
namespace {

bool overlap(const Rect& a, const Rect& b) {
  return a.x < b.x + b.w && b.x < a.x + a.w && a.y < b.y + b.h && b.y < a.y + a.h;
}

void expectSane(const FigureLayout& l, int panels) {
  ASSERT_EQ(static_cast<int>(l.panels.size()), panels);
  for (std::size_t i = 0; i < l.panels.size(); ++i) {
    const Rect& p = l.panels[i];
    EXPECT_EQ(p.w, p.h);
    EXPECT_GE(p.x, 0);
    EXPECT_GE(p.y, 0);
    EXPECT_LE(p.x + p.w, static_cast<float>(l.width));
    EXPECT_LE(p.y + p.h, static_cast<float>(l.height));
    for (std::size_t j = 0; j < i; ++j) EXPECT_FALSE(overlap(p, l.panels[j])) << i << " " << j;
    if (l.colorBar.w > 0) {
      EXPECT_FALSE(overlap(p, l.colorBar));
      EXPECT_GE(l.colorBar.x, p.x + p.w);
    }
  }
  if (l.colorBar.w > 0) {
    EXPECT_LE(l.colorBar.x + l.colorBar.w, static_cast<float>(l.width));
  }
}

TEST(FigureLayout, GridShapes) {
  EXPECT_EQ(defaultColumns(1), 1);
  EXPECT_EQ(defaultColumns(3), 3);
  EXPECT_EQ(defaultColumns(4), 2);  // Fig. 2: 2 x 2
  EXPECT_EQ(defaultColumns(9), 3);
  EXPECT_EQ(defaultColumns(10), 4);
}

TEST(FigureLayout, PanelsOfAGivenSize) {
  const FigureLayout l = layoutForPanelSize(4, 0, 500, true);
  expectSane(l, 4);
  EXPECT_EQ(l.columns, 2);
  EXPECT_EQ(l.rows, 2);
  EXPECT_EQ(l.panels[0].w, 500);
  EXPECT_EQ(l.panels[1].y, l.panels[0].y);  // (a) (b) on the first row
  EXPECT_GT(l.panels[2].y, l.panels[0].y);  // (c) (d) below
  EXPECT_EQ(l.height, 2 * 500 + static_cast<int>(l.panels[2].y - l.panels[0].y - 500));
  EXPECT_EQ(l.width, static_cast<int>(l.colorBar.x + l.colorBar.w));
  const FigureLayout single = layoutForPanelSize(1, 0, 400, false);
  expectSane(single, 1);
  EXPECT_EQ(single.width, 400);
  EXPECT_EQ(single.height, 400);
  EXPECT_EQ(single.colorBar.w, 0);
}

TEST(FigureLayout, FittedIntoAMovieFrame) {
  for (int n : {1, 2, 4}) {
    const FigureLayout l = layoutForImageSize(n, 0, 1920, 1080, true);
    EXPECT_EQ(l.width, 1920);
    EXPECT_EQ(l.height, 1080);
    expectSane(l, n);
  }
  const FigureLayout one = layoutForImageSize(1, 0, 1920, 1080, true);
  EXPECT_GE(one.panels[0].h, 1060);  // the panel takes (nearly) the full height
}

}  // namespace
}  // namespace rubble::render
