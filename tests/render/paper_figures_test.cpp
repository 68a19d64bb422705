// render/plot/paper_figures: the early-rise panel Ψ(L) − Ψ(0) of Figs. 4 and 9-10, which shows what
// runs too short for the fit measure, at the last quake every run reached.

#include <gtest/gtest.h>

#include <cmath>
#include <string>
#include <vector>

#include "render/plot/paper_figures.h"
#include "sim/analysis/run_analysis.h"

namespace rubble::render::plot {
namespace {

// A run of `quakes` quakes whose Ψ rises linearly from psi0 by `slope` per quake.
sim::RunRecord linearRun(double inertiaScale, double duration, int quakes, double psi0,
                         double slope) {
  sim::RunRecord r;
  r.scene.grains.inertiaScale = inertiaScale;
  r.scene.quake.duration = duration;
  r.scene.contact.mu = 0.5;
  r.dir = r.label = "J" + std::to_string(inertiaScale) + "T" + std::to_string(duration);
  for (int q = 0; q <= quakes; ++q) {
    sim::SeriesRow row;
    row.quake = q;
    row.bigPsi = psi0 + slope * q;
    r.series.push_back(row);
  }
  r.analysis = sim::analyzeSeries(r.series);
  return r;
}

const Figure* find(const std::vector<std::pair<std::string, Figure>>& figures,
                   const std::string& name) {
  for (const auto& [n, f] : figures)
    if (n == name) return &f;
  return nullptr;
}

TEST(PaperFigures, InertiaFigureShowsTheRiseAtTheCommonLastQuakeAndJStarInfinityAsALine) {
  std::vector<sim::RunRecord> runs = {linearRun(1.0, 1.25, 20, -0.1, 0.001),
                                      linearRun(100.0, 1.25, 30, 0.05, 0.002),
                                      linearRun(INFINITY, 1.25, 20, 0.0, 0.004),
                                      linearRun(INFINITY, 1.25, 25, 0.0, 0.006)};
  const auto figures = paperFigures(runs);
  const Figure* f = find(figures, "fig9_10_inertia.png");
  ASSERT_NE(f, nullptr);
  ASSERT_EQ(f->panels.size(), 3u);
  const Panel& rise = f->panels[2];
  EXPECT_NE(rise.yLabel.find("Ψ(20)"), std::string::npos) << rise.yLabel;  // L = 20: all reach it
  ASSERT_EQ(rise.series.size(), 1u);  // one μ
  ASSERT_EQ(rise.series[0].x.size(), 2u);
  EXPECT_EQ(rise.series[0].x[0], 1.0);
  EXPECT_NEAR(rise.series[0].y[0], 0.020, 1e-12);
  EXPECT_EQ(rise.series[0].x[1], 100.0);
  EXPECT_NEAR(rise.series[0].y[1], 0.040, 1e-12);
  ASSERT_EQ(rise.references.size(), 1u);  // J* = ∞: the mean over its two seeds
  EXPECT_NEAR(rise.references[0].y, 0.5 * (0.080 + 0.120), 1e-12);
}

TEST(PaperFigures, StrengthFigureHasTheRisePanel) {
  std::vector<sim::RunRecord> runs = {linearRun(1e4, 1.0, 10, 0.0, 0.001),
                                      linearRun(1e4, 1.5, 10, 0.0, 0.003)};
  const auto figures = paperFigures(runs);
  const Figure* f = find(figures, "fig4_strength.png");
  ASSERT_NE(f, nullptr);
  ASSERT_EQ(f->panels.size(), 3u);
  const Series& s = f->panels[2].series.at(0);
  ASSERT_EQ(s.y.size(), 2u);
  EXPECT_NEAR(s.y[0], 0.010, 1e-12);
  EXPECT_NEAR(s.y[1], 0.030, 1e-12);
}

}  // namespace
}  // namespace rubble::render::plot
