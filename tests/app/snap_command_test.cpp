// `rubble snap` through the real binary: the grid it writes, the frames it picks, its errors.

#include <gtest/gtest.h>

#include "picture_commands_test.h"
#include "render/figure_layout.h"
#include "render/png_io.h"

namespace rubble::app {
namespace {

using testing::PictureRun;
using testing::rubble;

TEST_F(PictureRun, SnapWritesAFig2StyleGrid) {
  const std::string out = (dir / "grid.png").string();
  const auto r = rubble("snap " + run + " --quakes 0,1,2,3 --size 160 --out " + out);
  ASSERT_EQ(r.code, 0) << r.output;
  EXPECT_NE(r.output.find("4 panels, quake 0, quake 1, quake 2, quake 3"), std::string::npos)
      << r.output;
  auto png = render::readPng(out);
  ASSERT_TRUE(png) << png.error().message;
  const render::FigureLayout l = render::layoutForPanelSize(4, 0, 160, true);
  EXPECT_EQ(png->width, l.width);
  EXPECT_EQ(png->height, l.height);
  // The pile covers most of each panel's central square (pores between grains stay white);
  // the gutter between panels is background.
  const render::Rgba8 white{255, 255, 255, 255};
  for (const render::Rect& p : l.panels) {
    int covered = 0, total = 0;
    for (int y = static_cast<int>(p.y + 0.4f * p.h); y < static_cast<int>(p.y + 0.6f * p.h); ++y)
      for (int x = static_cast<int>(p.x + 0.4f * p.w); x < static_cast<int>(p.x + 0.6f * p.w);
           ++x) {
        covered += png->at(x, y) != white;
        ++total;
      }
    EXPECT_GT(covered, total / 2);
  }
  EXPECT_EQ(
      png->at(static_cast<int>(l.panels[0].x + l.panels[0].w) + 1, static_cast<int>(l.height / 2)),
      white);
}

TEST_F(PictureRun, OneQuakeIsOnePanel) {
  const std::string out = (dir / "one.png").string();
  const auto r =
      rubble("snap " + run + " --quakes 2 --size 128 --no-colorbar --marks --out " + out);
  ASSERT_EQ(r.code, 0) << r.output;
  auto png = render::readPng(out);
  ASSERT_TRUE(png);
  EXPECT_EQ(png->width, 128);
  EXPECT_EQ(png->height, 128);
}

TEST_F(PictureRun, TimesPickTheNearestFramesAndChainsNeedContacts) {
  const std::string out = (dir / "slow.png").string();
  auto r = rubble("snap " + run + " --times 2.5,2.6 --chains --size 128 --out " + out);
  ASSERT_EQ(r.code, 0) << r.output;
  EXPECT_NE(r.output.find("t = 2.600000 s: using the nearest frame, t = 2.500000 s"),
            std::string::npos)
      << r.output;
  EXPECT_TRUE(render::readPng(out));
}

TEST_F(PictureRun, SeveralRunsGoSideBySide) {
  const std::string other = (dir / "other").string();
  ASSERT_EQ(rubble("run " + (dir / "tiny.toml").string() + " --quakes 2 --out " + other +
                   " --set init.seed=5")
                .code,
            0);
  const std::string out = (dir / "side.png").string();
  const auto r = rubble("snap " + run + " " + other + " --quakes 1,2 --size 128 --out " + out);
  ASSERT_EQ(r.code, 0) << r.output;
  // One column per run, one row per quake; the same backend, so panels name their runs.
  EXPECT_NE(r.output.find("run quake 1, other quake 1, run quake 2, other quake 2"),
            std::string::npos)
      << r.output;
  auto png = render::readPng(out);
  ASSERT_TRUE(png);
  const render::FigureLayout l = render::layoutForPanelSize(4, 2, 128, true);
  EXPECT_EQ(png->width, l.width);
  EXPECT_EQ(png->height, l.height);
  const auto missing = rubble("snap " + run + " " + other + " --quakes 3 --out " + out);
  EXPECT_EQ(missing.code, 2);  // `other` stops at quake 2
  EXPECT_NE(missing.output.find("holds quakes 0 to 2"), std::string::npos) << missing.output;
}

TEST_F(PictureRun, SnapErrorsSayWhatToDo) {
  auto r = rubble("snap " + run + " --quakes 7 --out " + (dir / "x.png").string());
  EXPECT_EQ(r.code, 2);
  EXPECT_NE(r.output.find("quake 7 is not in"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("holds quakes 0 to 3"), std::string::npos) << r.output;
  r = rubble("snap " + (dir / "nothing").string() + " --quakes 0");
  EXPECT_EQ(r.code, 2);
  EXPECT_NE(r.output.find("neither a run directory nor a trajectory file"), std::string::npos);
  r = rubble("snap " + run + " --quakes 0 --colormap jet");
  EXPECT_EQ(r.code, 2);
  EXPECT_NE(r.output.find("available: cubehelix, grey, redblue"), std::string::npos) << r.output;
  r = rubble("snap " + run);
  EXPECT_EQ(r.code, 2);
  EXPECT_NE(r.output.find("--quakes"), std::string::npos);
}

TEST_F(PictureRun, ARunWithoutFramesSaysSo) {
  const std::string bare = (dir / "bare").string();
  ASSERT_EQ(
      rubble("run " + (dir / "tiny.toml").string() + " --quakes 1 --no-frames --out " + bare).code,
      0);
  const auto r = rubble("snap " + bare + " --quakes 0");
  EXPECT_EQ(r.code, 2);
  EXPECT_NE(r.output.find("--no-frames"), std::string::npos) << r.output;
  const auto chains =
      rubble("run " + (dir / "tiny.toml").string() + " --quakes 1 --out " + bare + " --force");
  ASSERT_EQ(chains.code, 0);
  const auto noContacts = rubble("snap " + bare + " --quakes 1 --chains");
  EXPECT_EQ(noContacts.code, 2);
  EXPECT_NE(noContacts.output.find("--frames-contacts"), std::string::npos) << noContacts.output;
}

}  // namespace
}  // namespace rubble::app
