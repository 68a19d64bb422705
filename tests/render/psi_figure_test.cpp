// render/plot/psi_figure: where Fig. 3's legend goes. A few runs keep it in the top left corner;
// many put it under the axes, which give up the room it needs, so that it hides no curve and the
// page's foot does not cut it off (checked on the drawn PNG).

#include <gtest/gtest.h>

#include <unistd.h>

#include <filesystem>
#include <set>
#include <string>
#include <vector>

#include "plot_pixels.h"
#include "render/plot/psi_figure.h"
#include "render/png_io.h"
#include "sim/analysis/run_analysis.h"

namespace rubble::render::plot {
namespace {

// Run k of a family: Ψ rising linearly at a rate that grows with k, 300 quakes.
std::vector<sim::RunRecord> runs(int count) {
  std::vector<sim::RunRecord> out;
  for (int k = 0; k < count; ++k) {
    sim::RunRecord r;
    r.dir = r.label = "run-with-a-long-name-" + std::to_string(k);
    for (int q = 0; q <= 300; ++q) {
      sim::SeriesRow row;
      row.quake = q;
      row.bigPsi = 0.001 * (k + 1) * q;
      r.series.push_back(row);
    }
    r.analysis = sim::analyzeSeries(r.series);
    out.push_back(r);
  }
  return out;
}

TEST(PsiFigure, AFewRunsKeepTheLegendInTheCornerOfTheAxes) {
  const Figure f = psiFigure(runs(kLegendInsideMax), false, 1200, 800);
  ASSERT_FALSE(f.panels.empty());
  EXPECT_FALSE(f.panels[0].legendBelow);
  EXPECT_TRUE(f.panels[0].legendTopLeft);
}

TEST(PsiFigure, ManyRunsPutTheLegendUnderTheAxesInDistinctColoursAndThePageHoldsIt) {
  const int n = 9;
  for (const auto& [w, h] : std::vector<std::pair<int, int>>{{1200, 800}, {1200, 1000}, {2400, 1600}}) {
    const Figure f = psiFigure(runs(n), false, w, h);
    ASSERT_EQ(f.panels.size(), 1u);
    const Panel& p = f.panels[0];
    EXPECT_TRUE(p.legendBelow);
    EXPECT_GE(p.bottom, legendBelowShare(n, w, h) - 1e-12);
    std::set<int> colours;
    for (const Series& s : p.series)
      if (!s.label.empty()) colours.insert(s.colour % 10);
    EXPECT_EQ(colours.size(), static_cast<std::size_t>(n)) << "two runs share a colour";

    const std::string path = ::testing::TempDir() + "psi_legend_" + std::to_string(getpid()) + "_" +
                             std::to_string(w) + ".png";
    ASSERT_TRUE(savePlot(f, path));
    const auto im = readPng(path);
    ASSERT_TRUE(im) << im.error().message;
    std::filesystem::remove(path);
    // the legend's box closes above the page's foot: ink in the strip's lower part, none in the
    // last rows (a legend cut off by the foot would run through them)
    const int axesFoot = static_cast<int>((1.0 - p.bottom) * im->height);
    bool legendInk = false;
    for (int y = (axesFoot + im->height) / 2; y < im->height - 4; ++y) legendInk = legendInk || inkRow(*im, y);
    EXPECT_TRUE(legendInk) << w << "x" << h;
    for (int y = im->height - 3; y < im->height; ++y) EXPECT_FALSE(inkRow(*im, y)) << w << "x" << h << " row " << y;
  }
}

}  // namespace
}  // namespace rubble::render::plot
