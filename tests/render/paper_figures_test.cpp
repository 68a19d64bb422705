// render/plot/paper_figures: the early-rise panel Ψ(L) − Ψ(0) of Figs. 4 and 9-10, which shows what
// runs too short for the fit measure, at the last quake every run reached.

#include <gtest/gtest.h>

#include <unistd.h>

#include <cmath>
#include <filesystem>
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

// Runs of 30 quakes of a rise with τ = 1000 quakes: no fit resolves, so the Ψ∞ panel has no point
// and says "undetermined" over the J* the runs have, instead of an empty frame.
TEST(PaperFigures, AQualityPanelWithNoResolvedFitSaysUndetermined) {
  auto slow = [](double inertiaScale) {
    sim::RunRecord r = linearRun(inertiaScale, 1.25, 30, 0.0, 0.0);
    for (sim::SeriesRow& row : r.series) row.bigPsi = 0.5 * (1.0 - std::exp(-row.quake / 1000.0));
    r.analysis = sim::analyzeSeries(r.series);
    return r;
  };
  std::vector<sim::RunRecord> runs = {slow(1.0), slow(100.0), slow(INFINITY)};
  for (const sim::RunRecord& r : runs) ASSERT_FALSE(sim::shownFit(r.analysis).ok()) << r.label;
  const auto figures = paperFigures(runs);
  const Figure* f = find(figures, "fig9_10_inertia.png");
  ASSERT_NE(f, nullptr);
  const Panel& quality = f->panels[0];
  EXPECT_NE(quality.title.find("undetermined"), std::string::npos) << quality.title;
  ASSERT_TRUE(quality.xMin && quality.xMax);
  EXPECT_EQ(*quality.xMin, 1.0);
  EXPECT_EQ(*quality.xMax, 100.0);
}

// Every figure of runs that resolve nothing is drawn (it once hung: an undetermined τ panel on a
// log axis got the limit 0, and PLplot looped over the ticks from log10(0)).
TEST(PaperFigures, FiguresOfRunsThatResolveNothingAreDrawn) {
  auto flat = [](double duration, double inertiaScale) {
    sim::RunRecord r = linearRun(inertiaScale, duration, 1, -0.06, 0.002);
    r.scene.contact.mu = duration;  // vary μ too, so that every figure applies
    r.analysis = sim::analyzeSeries(r.series);
    return r;
  };
  std::vector<sim::RunRecord> runs = {flat(0.75, 1.0), flat(1.25, 100.0), flat(1.75, INFINITY)};
  const std::filesystem::path dir =
      std::filesystem::temp_directory_path() / ("rubble_paper_figures_" + std::to_string(::getpid()));
  std::filesystem::create_directories(dir);
  for (const auto& [name, figure] : paperFigures(runs)) {
    const auto saved = savePlot(figure, (dir / name).string());
    EXPECT_TRUE(saved) << name;
    EXPECT_GT(std::filesystem::file_size(dir / name), 1000u) << name;
  }
  std::filesystem::remove_all(dir);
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

// A departure's runs never pass for the paper's model: every figure of them carries the note,
// with the count when only some runs depart; the paper's law has none.
TEST(PaperFigures, EveryFigureOfRunsThatDepartNamesTheDeparture) {
  std::vector<sim::RunRecord> runs = {linearRun(1.0, 1.25, 20, 0.0, 0.001),
                                      linearRun(100.0, 1.25, 20, 0.0, 0.002),
                                      linearRun(INFINITY, 1.25, 20, 0.0, 0.004)};
  for (const auto& [name, fig] : paperFigures(runs)) EXPECT_TRUE(fig.note.empty()) << name;
  runs[0].scene.departure.torqueDamping = 0.7;
  runs[1].scene.departure.torqueDamping = 0.7;
  const auto figures = paperFigures(runs);
  ASSERT_FALSE(figures.empty());
  for (const auto& [name, fig] : figures)
    EXPECT_EQ(fig.note, "departs from the paper: departure.torque_damping = 0.7 (in 2 of 3 runs)")
        << name;
}

}  // namespace
}  // namespace rubble::render::plot
