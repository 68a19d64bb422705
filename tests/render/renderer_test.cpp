// Pixels of small OSMesa renders. Expected colours come from the colormap definition and the
// geometry (coverage clamp(r - d + 0.5, 0, 1) at pixel centres), never from an earlier render.

#include "render/renderer.h"

#include <gtest/gtest.h>

#include <cmath>

#include "render/colormap.h"
#include "render/figure.h"
#include "render/scene_builder.h"
#include "test_snapshots.h"

namespace rubble::render {
namespace {

const std::string kAssets = RUBBLE_SOURCE_DIR "/assets";

class RendererTest : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    auto r = Renderer::create();
    ASSERT_TRUE(r) << r.error().message;
    renderer = std::move(*r).release();
  }
  static void TearDownTestSuite() { delete renderer; }

  const Image& draw(const DrawList& list) {
    auto s = renderer->render(list);
    EXPECT_TRUE(s) << (s ? "" : s.error().message);
    return renderer->image();
  }

  static Renderer* renderer;
};

Renderer* RendererTest::renderer = nullptr;

// |a - b| <= tol in r, g, b.
::testing::AssertionResult near(Rgba8 a, Rgba8 b, int tol) {
  if (std::abs(a.r - b.r) <= tol && std::abs(a.g - b.g) <= tol && std::abs(a.b - b.b) <= tol)
    return ::testing::AssertionSuccess();
  return ::testing::AssertionFailure()
         << "(" << int(a.r) << "," << int(a.g) << "," << int(a.b) << ") vs (" << int(b.r) << ","
         << int(b.g) << "," << int(b.b) << ")";
}

Rgba8 blend(Rgba8 fg, Rgba8 bg, double a) {
  auto c = [&](int f, int b) {
    return static_cast<std::uint8_t>(std::lround(a * f + (1 - a) * b));
  };
  return {c(fg.r, bg.r), c(fg.g, bg.g), c(fg.b, bg.b), 255};
}

Rgba8 shade(Rgba8 c, double k) {
  auto s = [&](int v) { return static_cast<std::uint8_t>(std::lround(v * k)); };
  return {s(c.r), s(c.g), s(c.b), 255};
}

TEST_F(RendererTest, ContextIsCoreProfileOnLlvmpipe) {
  EXPECT_NE(renderer->glVersion().find("Core Profile"), std::string::npos) << renderer->glVersion();
  EXPECT_NE(renderer->glRenderer().find("llvmpipe"), std::string::npos) << renderer->glRenderer();
}

TEST_F(RendererTest, DiskCentreHasItsColormapColourAndTheBackgroundIsTheBackground) {
  auto cm = Colormap::load(kDefaultColormap, kAssets);
  ASSERT_TRUE(cm);
  // A small grain (R = 0.5) at O, seen through a 10 m window on a 64 px panel.
  const testing::TestPile s = testing::makeSnapshot({{0, 0, 0.5, false}, {2.5, 2.5, 1.1, true}});
  const PanelMapping map{{0, 0, 64, 64}, {0, 0, 5}};
  const ColorScale scale{0.2, 1.2};
  DrawList list;
  list.width = list.height = 64;
  list.background = {0.1f, 0.2f, 0.3f, 1.0f};
  addGrains(list, s, map, *cm, scale, PanelStyle{});
  const Image& im = draw(list);
  EXPECT_EQ(im.at(32, 32), toRgba8(cm->sample(scale.unit(0.5))));  // small: red side
  EXPECT_EQ(im.at(48, 15), toRgba8(cm->sample(scale.unit(1.1))));  // large, up and right
  for (auto [x, y] : {std::pair{0, 0}, {63, 0}, {0, 63}, {63, 63}, {10, 50}})
    EXPECT_EQ(im.at(x, y), toRgba8(list.background)) << x << "," << y;
}

TEST_F(RendererTest, AnAntiAliasedEdgeLiesBetweenDiskAndBackground) {
  const Color fill{0.9f, 0.1f, 0.2f, 1.0f}, bg{0.0f, 0.3f, 1.0f, 1.0f};
  DrawList list;
  list.width = list.height = 64;
  list.background = bg;
  list.disks.push_back({32.0f, 32.5f, 10.3f, fill, 0.0f, false});
  const Image& im = draw(list);
  const Rgba8 f = toRgba8(fill), b = toRgba8(bg);
  // Row 32 (pixel centres at y = 32.5): column 41 lies at d = 9.5 (inside), 42 at d = 10.5
  // (coverage 10.3 - 10.5 + 0.5 = 0.3), 43 at d = 11.5 (outside).
  EXPECT_TRUE(near(im.at(41, 32), f, 1));
  EXPECT_TRUE(near(im.at(42, 32), blend(f, b, 0.3), 2));
  EXPECT_TRUE(near(im.at(43, 32), b, 0));
  const Rgba8 edge = im.at(42, 32);
  EXPECT_LT(edge.r, f.r);
  EXPECT_GT(edge.r, b.r);
  EXPECT_GT(edge.b, f.b);
  EXPECT_LT(edge.b, b.b);
  // The same on the left side: column 21 at d = 10.5.
  EXPECT_TRUE(near(im.at(21, 32), blend(f, b, 0.3), 2));
}

TEST_F(RendererTest, TheRimIsTheFillDarkened) {
  const Color fill{0.2f, 0.4f, 0.8f, 1.0f};
  DrawList list;
  list.width = list.height = 64;
  list.diskStyle.outlineWidth = 2.0f;
  list.disks.push_back({32.0f, 32.5f, 20.0f, fill, 0.0f, false});
  const Image& im = draw(list);
  // Column 50: d = 18.5, one pixel inside the 2 px rim's inner edge at 18.
  EXPECT_TRUE(near(im.at(50, 32), shade(toRgba8(fill), list.diskStyle.outlineShade), 1));
  EXPECT_TRUE(near(im.at(40, 32), toRgba8(fill), 0));
}

TEST_F(RendererTest, AGrainsOrientationMarkTurnsWhenItsAngleTurns) {
  auto cm = Colormap::load(kDefaultColormap, kAssets);
  ASSERT_TRUE(cm);
  const PanelMapping map{{0, 0, 80, 80}, {0, 0, 2}};  // 20 px per metre
  const ColorScale scale{0.2, 1.2};
  PanelStyle style;
  style.marks = true;
  auto render = [&](double angle) {
    const testing::TestPile s = testing::makeSnapshot({{0, 0, 1.0, true, angle}});
    DrawList list;
    list.width = list.height = 80;
    addGrains(list, s, map, *cm, scale, style);
    return draw(list);  // copies the image
  };
  const Rgba8 fill = toRgba8(cm->sample(scale.unit(1.0)));
  const Rgba8 mark = shade(fill, DiskStyle{}.markShade);
  // The disk spans 20 px around (40, 40). Probe 10 px right of the centre and 10 px above it.
  const Image east = render(0.0);
  EXPECT_TRUE(near(east.at(50, 40), mark, 1));
  EXPECT_TRUE(near(east.at(40, 30), fill, 0));
  const Image north = render(M_PI / 2);  // counter-clockwise in the world: up on the image
  EXPECT_TRUE(near(north.at(40, 30), mark, 1));
  EXPECT_TRUE(near(north.at(50, 40), fill, 0));
  const Image west = render(M_PI);
  EXPECT_TRUE(near(west.at(30, 40), mark, 1));
  EXPECT_TRUE(near(west.at(50, 40), fill, 0));
}

TEST_F(RendererTest, RowZeroIsTheTopOfTheImage) {
  DrawList list;
  list.width = 40;
  list.height = 30;
  list.disks.push_back({20.0f, 5.0f, 3.0f, {0, 0, 0, 1}, 0.0f, false});
  const Image& im = draw(list);
  EXPECT_EQ(im.width, 40);
  EXPECT_EQ(im.height, 30);
  EXPECT_EQ(im.at(20, 5), (Rgba8{0, 0, 0, 255}));
  EXPECT_EQ(im.at(20, 24), (Rgba8{255, 255, 255, 255}));
}

TEST_F(RendererTest, RectanglesChainsAndTextLandWhereAsked) {
  DrawList list;
  list.width = 120;
  list.height = 60;
  list.addRect(10, 10, 30, 20, {1, 0, 0, 1});
  LineItem segment;
  segment.x0 = 40;
  segment.y0 = segment.y1 = 40;
  segment.x1 = 100;
  segment.halfWidth = 2.0f;
  segment.color = {0, 0, 1, 1};
  list.lines.push_back(segment);
  list.texts.push_back({"Ψ", 60, 5, 20, false, {0, 0, 0, 1}, TextAnchor::TopLeft});
  const Image& im = draw(list);
  EXPECT_EQ(im.at(10, 10), (Rgba8{255, 0, 0, 255}));  // rectangle edges are exact
  EXPECT_EQ(im.at(29, 19), (Rgba8{255, 0, 0, 255}));
  EXPECT_EQ(im.at(30, 15), (Rgba8{255, 255, 255, 255}));
  EXPECT_EQ(im.at(15, 20), (Rgba8{255, 255, 255, 255}));
  EXPECT_EQ(im.at(70, 40), (Rgba8{0, 0, 255, 255}));  // segment of half-width 2 about y = 40
  EXPECT_EQ(im.at(70, 38), (Rgba8{0, 0, 255, 255}));
  EXPECT_EQ(im.at(70, 43), (Rgba8{255, 255, 255, 255}));
  // The glyph: dark pixels right of x = 60 and below y = 5, none left of it.
  int dark = 0, stray = 0;
  for (int y = 0; y < 35; ++y)
    for (int x = 40; x < 100; ++x) {
      const bool isDark = im.at(x, y).r < 128;
      if (isDark && x >= 60 && y >= 5) ++dark;
      if (isDark && (x < 59 || y < 4)) ++stray;
    }
  EXPECT_GT(dark, 20);
  EXPECT_EQ(stray, 0);
}

TEST_F(RendererTest, TheColourBarShowsTheColormapRowByRowWithoutSeams) {
  auto cm = Colormap::load(kDefaultColormap, kAssets);
  ASSERT_TRUE(cm);
  DrawList list;
  list.width = 120;
  list.height = 400;
  list.background = {0, 0, 0, 1};  // a seam would show the background
  addColorBar(list, {0, 0, 120, 400}, *cm, {0.2, 1.2}, PanelStyle{});
  const Image& im = draw(list);
  // The bar spans rows 60 … 339 (t = 1 at the top) and columns 14 … 37.
  int checked = 0;
  for (int y = 60; y < 340; ++y) {
    const double t = (340.0 - (y + 0.5)) / 280.0;
    ASSERT_TRUE(near(im.at(26, y), toRgba8(cm->sample(t)), 1)) << "row " << y;
    ++checked;
  }
  EXPECT_EQ(checked, 280);
}

TEST_F(RendererTest, APopulationFigureShowsTwoSwatchesInTheGrainsColours) {
  // Coloured by population, the colour bar's swatches have exactly the colours of the large and
  // the small grain (centre pixels of the disks and of the squares), and the bar column holds no
  // colour of a gradient between them.
  auto cm = Colormap::load(kDefaultColormap, kAssets);
  ASSERT_TRUE(cm);
  const testing::TestPile pile = testing::makeSnapshot({{-4, 0, 0.5, false}, {4, 0, 1.0, true}});
  FigureStyle style;
  style.panelSize = 300;
  GrainValues values;
  values.perPanel = {{0.0, 1.0}};
  values.scale = {0.0, 1.0};
  values.title = "population";
  values.swatches = {{1.0, "large"}, {0.0, "small"}};
  style.values = values;
  auto list = buildFigure({pile}, {""}, *cm, style);
  ASSERT_TRUE(list) << list.error().message;
  const LineItem* swatch[2] = {nullptr, nullptr};
  for (const LineItem& l : list->lines) {
    ASSERT_FALSE(l.gradient);
    for (int k = 0; k < 2; ++k)
      if (toRgba8(l.color) == toRgba8(list->disks[1 - k].fill)) swatch[k] = &l;
  }
  ASSERT_NE(swatch[0], nullptr);
  ASSERT_NE(swatch[1], nullptr);
  const Image& im = draw(*list);
  for (int k = 0; k < 2; ++k) {
    const DiskItem& d = list->disks[static_cast<std::size_t>(1 - k)];
    const Rgba8 grain = im.at(static_cast<int>(d.x), static_cast<int>(d.y));
    EXPECT_EQ(grain, toRgba8(d.fill));
    const LineItem& s = *swatch[k];
    EXPECT_EQ(im.at(static_cast<int>(0.5f * (s.x0 + s.x1)), static_cast<int>(s.y0)), grain);
  }
  // Down the swatches' middle column from the first swatch's top to the last one's bottom: only
  // the two colours, the frame and the background.
  const int x = static_cast<int>(0.5f * (swatch[0]->x0 + swatch[0]->x1));
  const Rgba8 frame = toRgba8(PanelStyle{}.text), background = toRgba8(list->background);
  for (int y = static_cast<int>(swatch[0]->y0 - swatch[0]->halfWidth);
       y < static_cast<int>(swatch[1]->y0 + swatch[1]->halfWidth); ++y) {
    const Rgba8 c = im.at(x, y);
    EXPECT_TRUE(c == toRgba8(list->disks[1].fill) || c == toRgba8(list->disks[0].fill) ||
                c == frame || c == background)
        << "row " << y;
  }
}

TEST_F(RendererTest, ClipRegionsKeepAPanelsGrainsInside) {
  // Two disks and a segment straddling x = 40: the first disk and the segment are clipped to the
  // left half (a zoomed panel), the second disk, listed after the region, is not.
  DrawList list;
  list.width = 80;
  list.height = 40;
  list.background = {1, 1, 1, 1};
  const Color red{1, 0, 0, 1}, blue{0, 0, 1, 1};
  DiskItem a;
  a.x = 40;
  a.y = 10;
  a.r = 8;
  a.fill = red;
  list.disks.push_back(a);
  LineItem l;
  l.x0 = 20;
  l.x1 = 60;
  l.y0 = l.y1 = 20;
  l.halfWidth = 2;
  l.color = blue;
  list.lines.push_back(l);
  list.clips.push_back({0, 0, 40, 40, 1, 1});
  DiskItem b = a;
  b.y = 30;
  list.disks.push_back(b);
  const Image& im = draw(list);
  const Rgba8 white = toRgba8(list.background);
  EXPECT_TRUE(near(im.at(37, 10), toRgba8(red), 1));  // inside the region
  EXPECT_TRUE(near(im.at(43, 10), white, 0));         // cut off at x = 40
  EXPECT_TRUE(near(im.at(37, 20), toRgba8(blue), 1));
  EXPECT_TRUE(near(im.at(43, 20), white, 0));
  EXPECT_TRUE(near(im.at(43, 30), toRgba8(red), 1));  // after the region: whole
  EXPECT_TRUE(near(im.at(37, 30), toRgba8(red), 1));
}

TEST_F(RendererTest, SizesChangeBetweenFrames) {
  for (int size : {32, 200, 48}) {
    DrawList list;
    list.width = size;
    list.height = size / 2;
    list.background = {0, 1, 0, 1};
    const Image& im = draw(list);
    EXPECT_EQ(im.width, size);
    EXPECT_EQ(im.at(size - 1, size / 2 - 1), (Rgba8{0, 255, 0, 255}));
  }
  DrawList huge;
  huge.width = 20000;
  huge.height = 10;
  EXPECT_FALSE(renderer->render(huge));
}

}  // namespace
}  // namespace rubble::render
