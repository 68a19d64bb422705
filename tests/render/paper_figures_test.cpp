// render/plot/paper_figures: the early-rise panel Ψ(L) − Ψ(0) of Figs. 4 and 9-10, which shows what
// runs too short for the fit measure, at the last quake every run reached; and the figures' layout
// (legends above the points, one x axis per grid, labels that neither meet nor leave the page).

#include <gtest/gtest.h>

#include <unistd.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <map>
#include <optional>
#include <string>
#include <vector>

#include "plot_pixels.h"
#include "render/plot/paper_figures.h"
#include "render/png_io.h"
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

// f drawn by savePlot to a temporary PNG (tag names it) and read back, the file removed; the
// layout savePlot reports goes to `layout` if given.
sim::Result<Image> drawn(const Figure& f, const std::string& tag, PlotLayout* layout = nullptr) {
  const std::string path = ::testing::TempDir() + tag + "_" + std::to_string(getpid()) + ".png";
  if (sim::Status saved = savePlot(f, path, layout); !saved) return saved.error();
  auto im = readPng(path);
  std::filesystem::remove(path);
  return im;
}

// Fig. 4's smallest grid: two quake strengths, T_S = 1.0 and 1.5 s, 10 quakes each.
std::vector<sim::RunRecord> twoStrengths() {
  return {linearRun(1e4, 1.0, 10, 0.0, 0.001), linearRun(1e4, 1.5, 10, 0.0, 0.003)};
}

// The figure `name` of paperFigures(runs) if it is there with its three panels (Figs. 4, 9-10).
std::optional<Figure> threePanelFigure(const std::vector<sim::RunRecord>& runs,
                                       const std::string& name) {
  const auto figures = paperFigures(runs);
  const Figure* f = find(figures, name);
  if (!f || f->panels.size() != 3u) return std::nullopt;
  return *f;
}

TEST(PaperFigures, InertiaFigureShowsTheRiseAtTheCommonLastQuakeAndJStarInfinityAsALine) {
  std::vector<sim::RunRecord> runs = {linearRun(1.0, 1.25, 20, -0.1, 0.001),
                                      linearRun(100.0, 1.25, 30, 0.05, 0.002),
                                      linearRun(INFINITY, 1.25, 20, 0.0, 0.004),
                                      linearRun(INFINITY, 1.25, 25, 0.0, 0.006)};
  const auto f = threePanelFigure(runs, "fig9_10_inertia.png");
  ASSERT_TRUE(f) << "fig9_10_inertia.png with three panels";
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
// and says "undetermined" over the J* the runs have, instead of an empty frame, on the same J*
// axis as the other panels (it showed 10⁻² … 10⁴ over their 10⁻³ … 10⁵).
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
  EXPECT_LE(*quality.xMin, 1.0);
  EXPECT_GE(*quality.xMax, 100.0);
  EXPECT_GT(*quality.xMin, 0.5);  // not the decades below and above the runs'
  EXPECT_LT(*quality.xMax, 200.0);
  for (std::size_t k = 1; k < f->panels.size(); ++k) {  // the same J* axis in every panel
    ASSERT_TRUE(f->panels[k].xMin && f->panels[k].xMax) << k;
    EXPECT_EQ(*f->panels[k].xMin, *quality.xMin) << k;
    EXPECT_EQ(*f->panels[k].xMax, *quality.xMax) << k;
  }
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
  const auto f = threePanelFigure(twoStrengths(), "fig4_strength.png");
  ASSERT_TRUE(f) << "fig4_strength.png with three panels";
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

// A run of 300 quakes whose rise Ψ∞ (1 − e^{−n/40}) is determined (its own scatter added), at
// friction μ and strength T_S, with the mobilities d̄_l, d̄_s given.
sim::RunRecord determinedRun(double mu, double duration, double psiInf, double dLarge, double dSmall) {
  sim::RunRecord r = linearRun(1e4, duration, 300, 0.0, 0.0);
  r.scene.contact.mu = mu;
  r.dir = r.label = "mu" + std::to_string(mu) + "T" + std::to_string(duration);
  for (sim::SeriesRow& row : r.series)
    row.bigPsi = psiInf * (1.0 - std::exp(-row.quake / 40.0)) + 0.003 * std::sin(2.1 * row.quake + 0.3);
  r.analysis = sim::analyzeSeries(r.series);
  r.analysis.mobility.dLarge = dLarge;
  r.analysis.mobility.dSmall = dSmall;
  r.analysis.mobility.dAll = 0.5 * (dLarge + dSmall);
  return r;
}

std::string boxText(const PageBox& b) {
  return "[" + std::to_string(b.x0) + ", " + std::to_string(b.y0) + "; " + std::to_string(b.x1) +
         ", " + std::to_string(b.y1) + "]";
}

// Fig. 5's three panels, Fig. 7's and Fig. 4's Ψ∞ panel, drawn: each legend found a place that
// covers none of its panel's points, error bars or lines, and every marker and error bar lies
// inside its axes, off the frame. (Fig. 5's d̄_l − d̄_s legend hid the points at large μ, Fig.
// 7's the largest Ψ∞, and Fig. 4's largest Ψ∞ had its error bar on the frame.)
TEST(PaperFigures, LegendsOfFigs4To7SitAboveThePoints) {
  std::vector<sim::RunRecord> runs = {
      determinedRun(0.0, 1.75, 0.85, 0.28, 0.32), determinedRun(0.4, 1.75, 0.95, 0.12, 0.13),
      determinedRun(0.8, 1.75, 0.99, 0.16, 0.17), determinedRun(0.8, 1.5, 0.97, 0.15, 0.16)};
  for (const sim::RunRecord& r : runs) ASSERT_TRUE(sim::shownFit(r.analysis).ok()) << r.label;
  const auto figures = paperFigures(runs);
  for (const char* name : {"fig5_mobility_vs_mu.png", "fig7_quality_vs_mobility_difference.png", "fig4_strength.png"}) {
    const Figure* f = find(figures, name);
    ASSERT_NE(f, nullptr) << name;
    PlotLayout layout;
    const auto im = drawn(*f, std::string("legends4to7_") + name, &layout);
    ASSERT_TRUE(im) << name << ": " << im.error().message;
    ASSERT_FALSE(layout.legends.empty()) << name;
    for (const PlotLayout::Legend& l : layout.legends) {
      EXPECT_TRUE(l.clear) << name << " panel " << l.panel;
      for (const auto& [panel, o] : layout.obstacles)
        EXPECT_FALSE(panel == l.panel && l.box.overlaps(o))
            << name << " panel " << l.panel << ": legend " << boxText(l.box) << " over " << boxText(o);
    }
    for (std::size_t i = 0; i < layout.obstacles.size(); ++i) {
      if (layout.obstacleIsLine[i]) continue;
      const auto& [panel, o] = layout.obstacles[i];
      const Panel& p = f->panels.at(panel);
      const double top = (1.0 - p.top) * f->height, foot = (1.0 - p.bottom) * f->height;
      EXPECT_GT(o.y0, top + 1) << name << " panel " << panel << ": " << boxText(o) << " on the top frame";
      EXPECT_LT(o.y1, foot - 1) << name << " panel " << panel << ": " << boxText(o) << " on the foot";
    }
  }
}

// Fig. 4's grid of three panels, drawn: the last panel's x label (T_S, subscript and all) ends
// above the page's foot, and between one panel's x label and the next one's title there are
// blank rows (the label ran into the title, the last label off the page).
TEST(PaperFigures, GridPanelsKeepTheirXLabelsOffTheNextTitleAndOnThePage) {
  const auto fig4 = threePanelFigure(twoStrengths(), "fig4_strength.png");
  ASSERT_TRUE(fig4) << "fig4_strength.png with three panels";
  const Figure* f4 = &*fig4;
  Figure small = *f4;  // the same grid on a smaller page
  small.width = 1200;
  small.height = 800;
  gridLayout(small, 3, 1);
  int page = 0;
  for (const Figure* f : {f4, static_cast<const Figure*>(&small)}) {
    const auto im = drawn(*f, "grid_labels_" + std::to_string(page++));
    ASSERT_TRUE(im) << im.error().message;
    const std::string size = std::to_string(im->width) + "x" + std::to_string(im->height);
    for (int y = im->height - 3; y < im->height; ++y) EXPECT_FALSE(inkRow(*im, y)) << size << " row " << y;
    for (std::size_t k = 0; k + 1 < f->panels.size(); ++k) {
      const int foot = static_cast<int>((1.0 - f->panels[k].bottom) * im->height) + 2;
      const int head = static_cast<int>((1.0 - f->panels[k + 1].top) * im->height) - 2;
      int blank = 0, longest = 0;
      for (int y = foot; y < head; ++y) {
        blank = inkRow(*im, y) ? 0 : blank + 1;
        longest = std::max(longest, blank);
      }
      EXPECT_GE(longest, 8) << size << ": panel " << k << "'s x label meets panel " << k + 1 << "'s title";
    }
  }
}

// A run whose fit is given (not fitted): `status` "ok" (τ, Ψ∞) or "unresolved" (τ ≳ tauLow), at
// friction μ, inertia J*, strength T_S, seed; mobility d̄ = dAll (d̄_l = d̄_s + diff).
sim::RunRecord givenFit(double mu, double inertiaScale, double duration, std::uint64_t seed,
                        double dAll, double diff, const char* status, double tau, double psiInf,
                        double tauLow) {
  sim::RunRecord r;
  r.scene.contact.mu = mu;
  r.scene.grains.inertiaScale = inertiaScale;
  r.scene.quake.duration = duration;
  r.scene.init.seed = seed;
  r.dir = r.label = "mu" + std::to_string(mu) + "J" + std::to_string(inertiaScale) + "T" +
                    std::to_string(duration) + "s" + std::to_string(seed);
  for (int q = 0; q <= 10; ++q) {
    sim::SeriesRow row;
    row.quake = q;
    row.bigPsi = 0.01 * q;
    r.series.push_back(row);
  }
  r.analysis.fit.status = status;
  r.analysis.fit.tau = tau;
  r.analysis.fit.psiInf = psiInf;
  r.analysis.fit.tauLow = tauLow;
  r.analysis.offsetFit.status = "no-trend";
  r.analysis.mobility.dAll = dAll;
  r.analysis.mobility.dSmall = dAll - 0.5 * diff;
  r.analysis.mobility.dLarge = dAll + 0.5 * diff;
  return r;
}

// The pooled long runs of Figs. 6-7 (docs/results/fig6_7/report), three seeds a point: four
// determined points named by J* and T_S, four points whose τ is a lower bound (seeds' bounds far
// apart), and one more determined point beside T_S = 1.5 s's (J* = 10², crowding its label).
std::vector<sim::RunRecord> pooledLongRuns() {
  std::vector<sim::RunRecord> runs;
  auto point = [&](double mu, double js, double ts, double invD, double diff, const char* status,
                   double tau, double psiInf) {
    for (std::uint64_t seed = 1; seed <= 3; ++seed) {
      const double k = static_cast<double>(seed) - 2.0;  // -1, 0, 1
      runs.push_back(givenFit(mu, js, ts, seed, 1.0 / (invD * (1.0 + 0.003 * k)), diff * (1.0 + 0.05 * k),
                              status, tau * (1.0 + 0.04 * k), psiInf + 0.005 * k, tau * (1.0 + 0.6 * k)));
    }
  };
  point(0.4, 1e4, 1.75, 3.58, 0.0006, "ok", 813, 0.858);
  point(0.8, 1e4, 1.75, 2.83, -0.0011, "ok", 280, 0.973);
  point(0.8, 1e4, 1.5, 4.15, -0.0006, "ok", 604, 0.985);
  point(0.8, INFINITY, 1.25, 5.09, 0.0029, "ok", 590, 0.986);
  point(0.8, 100.0, 1.5, 4.4, -0.0004, "ok", 640, 0.98);
  point(0.0, 1e4, 1.75, 1.78, 0.008, "unresolved", 290, NAN);
  point(0.2, 1e4, 1.75, 3.67, -0.004, "unresolved", 3500, NAN);
  point(0.6, 1e4, 1.75, 3.18, 0.006, "unresolved", 380, NAN);
  point(0.8, 1e4, 1.25, 6.5, 0.004, "unresolved", 1200, NAN);
  return runs;
}

// A pixel of a colour (not the white page, the grey grid or the black ink): the data's palette.
bool chromatic(const Image& im, int x, int y) {
  const std::uint8_t* p = &im.rgba[static_cast<std::size_t>(y * im.stride() + 4 * x)];
  return std::max({p[0], p[1], p[2]}) - std::min({p[0], p[1], p[2]}) > 60;
}


// Figs. 6 and 7's point labels, drawn: each covers no other label, no point, error bar or arrow,
// nor the legend, and every coloured pixel inside the axes is in a label's box or in one of those
// (the boxes are where the text is). Fig. 6's labels once sat at fixed offsets: "J* = ∞, T_S =
// 1.25" under the T_S = 1.5 s point, labels over one another.
TEST(PaperFigures, PointLabelsOfFigs6And7CoverNothingElse) {
  const auto figures = paperFigures(pooledLongRuns());
  for (const char* name : {"fig6_tau_vs_inverse_mobility.png", "fig7_quality_vs_mobility_difference.png"}) {
    const Figure* f = find(figures, name);
    ASSERT_NE(f, nullptr) << name;
    PlotLayout layout;
    const auto im = drawn(*f, std::string("labels_") + name, &layout);
    ASSERT_TRUE(im) << name << ": " << im.error().message;
    ASSERT_EQ(layout.labels.size(), 5u) << name;  // the determined points
    for (std::size_t a = 0; a < layout.labels.size(); ++a) {
      const PlotLayout::Label& la = layout.labels[a];
      EXPECT_TRUE(la.clear) << name << ": '" << la.text << "'";
      for (std::size_t b = a + 1; b < layout.labels.size(); ++b)
        EXPECT_FALSE(la.box.overlaps(layout.labels[b].box))
            << name << ": '" << la.text << "' " << boxText(la.box) << " over '" << layout.labels[b].text
            << "' " << boxText(layout.labels[b].box);
      for (const auto& [panel, o] : layout.obstacles)
        EXPECT_FALSE(la.box.overlaps(o)) << name << ": '" << la.text << "' " << boxText(la.box) << " over "
                                         << boxText(o);
      for (const PlotLayout::Legend& l : layout.legends)
        EXPECT_FALSE(la.box.overlaps(l.box)) << name << ": '" << la.text << "' over the legend";
    }
    const Panel& p = f->panels.at(0);
    const int ax0 = static_cast<int>(p.left * im->width) + 3, ax1 = static_cast<int>(p.right * im->width) - 3;
    const int ay0 = static_cast<int>((1 - p.top) * im->height) + 3,
              ay1 = static_cast<int>((1 - p.bottom) * im->height) - 3;
    auto inAny = [&](int x, int y) {
      auto in = [&](const PageBox& b) {
        return x >= b.x0 - 2 && x <= b.x1 + 2 && y >= b.y0 - 2 && y <= b.y1 + 2;
      };
      for (const auto& l : layout.labels)
        if (in(l.box)) return true;
      for (const auto& [panel, o] : layout.obstacles)
        if (in(o)) return true;
      for (const PlotLayout::Legend& l : layout.legends)
        if (in(l.box)) return true;
      return false;
    };
    int stray = 0;
    for (int y = ay0; y < ay1; ++y)
      for (int x = ax0; x < ax1; ++x)
        if (chromatic(*im, x, y) && !inAny(x, y) && stray++ < 5)
          ADD_FAILURE() << name << ": coloured pixel (" << x << ", " << y << ") outside every box";
    EXPECT_EQ(stray, 0) << name;
  }
}

// Every legend of the paper figures, drawn for the pooled long runs (fig6_7's report: most
// points at J* = 10⁴, T_S = 1.75 s, lower bounds among them): its box lies on the page and
// covers no marker, error bar or arrow of its panel (with a gap of 2 px), nor a line unless it
// says it found no free place (Figs. 9-10's τ and rise legends, a row per μ and T_S, taller than
// their panels less the J* = ∞ line: they cut that line). The legends sat top right whatever lay
// there: Figs. 9-10's over
// every point (all at J* = 10⁴), Fig. 4's τ legend over the T_S = 1.75 s points, Fig. 6's over
// μ = 0.2's bound.
TEST(PaperFigures, LegendsCoverNoData) {
  const auto figures = paperFigures(pooledLongRuns());
  int legends = 0, clear = 0;
  for (const auto& [name, f] : figures) {
    PlotLayout layout;
    const auto im = drawn(f, "legends_" + name, &layout);
    ASSERT_TRUE(im) << name << ": " << im.error().message;
    ASSERT_EQ(layout.obstacleIsLine.size(), layout.obstacles.size());
    for (const PlotLayout::Legend& l : layout.legends) {
      ++legends;
      clear += l.clear;
      const std::string at = name + " panel " + std::to_string(l.panel) + " legend " + boxText(l.box);
      EXPECT_GE(l.box.x0, 0) << at;
      EXPECT_GE(l.box.y0, 0) << at;
      EXPECT_LE(l.box.x1, f.width) << at;
      EXPECT_LE(l.box.y1, f.height) << at;
      const PageBox around{l.box.x0 - 2, l.box.y0 - 2, l.box.x1 + 2, l.box.y1 + 2};
      int covered = 0;
      for (std::size_t i = 0; i < layout.obstacles.size(); ++i) {
        const auto& [panel, o] = layout.obstacles[i];
        if (panel != l.panel || !around.overlaps(o) || (!l.clear && layout.obstacleIsLine[i])) continue;
        if (covered++ < 3) ADD_FAILURE() << at << " over " << boxText(o);
      }
      EXPECT_EQ(covered, 0) << at;
    }
  }
  EXPECT_GE(legends, 9);  // Figs. 4 (3), 5 (3), 6, 7, 9-10 (3), 8
  EXPECT_GE(clear, legends - 2);
}

// A pooled grid (fig6_7's report: Fig. 3's J* = ∞ and 10⁴ runs at T_S = 1.25 s beside J* = 10⁴
// at 1.5 s) varies more than the figure's legend key and x: Fig. 4 joined J* = ∞ at T_S = 1.25 and
// J* = 10⁴ at 1.5 in one μ = 0.8 line, and Figs. 9-10 drew the J* = 10⁴ points of two T_S as one
// μ and its J* = ∞ line without saying at which T_S. Now a series per μ and J* (Fig. 4) or per μ
// and T_S (Figs. 9-10), named so, each with one marker in every panel, and the J* = ∞ lines name
// their T_S; a grid that varies nothing else keeps its "μ = 0.8" series.
TEST(PaperFigures, PooledGridsSplitTheirSeriesByTheOtherKeysThatVary) {
  std::vector<sim::RunRecord> runs;
  for (std::uint64_t seed = 1; seed <= 2; ++seed) {
    const double k = static_cast<double>(seed);
    runs.push_back(givenFit(0.8, INFINITY, 1.25, seed, 0.3, 0.001, "ok", 590 + k, 0.986, 0));
    runs.push_back(givenFit(0.8, 1e4, 1.25, seed, 0.3, 0.001, "ok", 900 + k, 0.90, 0));
    runs.push_back(givenFit(0.8, 1e4, 1.5, seed, 0.3, 0.001, "ok", 600 + k, 0.98, 0));
  }
  const auto figures = paperFigures(runs);
  const Figure* f4 = find(figures, "fig4_strength.png");
  ASSERT_NE(f4, nullptr);
  std::map<std::string, Marker> marker;  // series label -> its marker, over the panels
  for (const Panel& p : f4->panels)
    for (const Series& s : p.series) {
      if (s.x.empty()) continue;
      EXPECT_TRUE(s.label.find("J* = ") != std::string::npos) << s.label;
      if (s.label.find("J* = ∞") != std::string::npos) {
        ASSERT_EQ(s.x.size(), 1u) << s.label;  // T_S = 1.25 only
      } else if (s.label.find("lower bound") == std::string::npos) {
        ASSERT_EQ(s.x.size(), 2u) << s.label;  // J* = 10⁴ at 1.25 and 1.5
      }
      if (marker.count(s.label)) EXPECT_EQ(marker[s.label], s.marker) << s.label;
      marker[s.label] = s.marker;
    }
  EXPECT_NE(marker["μ = 0.8, J* = ∞"], marker["μ = 0.8, J* = 10⁴"]);
  const Panel& quality = f4->panels.at(0);
  ASSERT_EQ(quality.series.size(), 2u);
  for (const Series& s : quality.series)
    if (s.label == "μ = 0.8, J* = ∞") EXPECT_NEAR(s.y.at(0), 0.986, 1e-12);

  const Figure* f9 = find(figures, "fig9_10_inertia.png");
  ASSERT_NE(f9, nullptr);
  const Panel& a = f9->panels.at(0);
  std::vector<std::string> labels;
  for (const Series& s : a.series) labels.push_back(s.label);
  std::sort(labels.begin(), labels.end());
  EXPECT_EQ(labels, (std::vector<std::string>{"μ = 0.8, T#dS#u = 1.25", "μ = 0.8, T#dS#u = 1.5"}));
  ASSERT_EQ(a.references.size(), 1u);
  EXPECT_NE(a.references[0].label.find("μ = 0.8, T#dS#u = 1.25: "), std::string::npos)
      << a.references[0].label;

  // nothing else varies: the series stay "μ = 0.8"
  std::vector<sim::RunRecord> plain;
  for (std::uint64_t seed = 1; seed <= 2; ++seed) {
    plain.push_back(givenFit(0.8, 1e4, 1.25, seed, 0.3, 0.001, "ok", 900, 0.90, 0));
    plain.push_back(givenFit(0.8, 1e4, 1.5, seed, 0.3, 0.001, "ok", 600, 0.98, 0));
  }
  const auto plainFigures = paperFigures(plain);
  const Figure* p4 = find(plainFigures, "fig4_strength.png");
  ASSERT_NE(p4, nullptr);
  ASSERT_EQ(p4->panels.at(0).series.size(), 1u);
  EXPECT_EQ(p4->panels.at(0).series[0].label, "μ = 0.8");
  EXPECT_EQ(p4->panels.at(0).series[0].marker, Marker::Circle);
}

// A point label writes J* = 10⁴ as a scientist does, not as the scene file ("10000.0"), J* = ∞
// as ∞, and the keys by the symbols of the legends and axes (J*, T_S), not "inertia_scale".
TEST(PaperFigures, PointLabelsWriteNumbersAsAScientistDoes) {
  const auto figures = paperFigures(pooledLongRuns());
  const Figure* f6 = find(figures, "fig6_tau_vs_inverse_mobility.png");
  ASSERT_NE(f6, nullptr);
  std::vector<std::string> labels;
  for (const Series& s : f6->panels.at(0).series)
    for (const std::string& l : s.pointLabels) labels.push_back(l);
  std::sort(labels.begin(), labels.end());
  EXPECT_EQ(labels, (std::vector<std::string>{"J* = 100, T#dS#u = 1.5", "J* = 10⁴, T#dS#u = 1.5",
                                              "J* = 10⁴, T#dS#u = 1.75", "J* = 10⁴, T#dS#u = 1.75",
                                              "J* = ∞, T#dS#u = 1.25"}));
}

// Where τ is only a lower bound (Figs. 4, 6 and 9-10), the point reads as one: a marker with an
// arrow up, no error bars (the seeds' bounds, far apart, drew a two-sided bar), and the legend
// says "lower bound". Drawn: below the marker nothing, and above it, 6-7 px either side of its
// centre column (inside an error bar's 8-px cap, outside the arrow's head), no whisker cap; the
// centre column above it carries the arrow. Three determined points and two bounds, apart.
TEST(PaperFigures, LowerBoundsAreOneSided) {
  std::vector<sim::RunRecord> runs;
  for (std::uint64_t seed = 1; seed <= 3; ++seed) {
    const double k = static_cast<double>(seed) - 2.0;
    runs.push_back(givenFit(0.8, 1e4, 1.75, seed, 1 / 2.83, 0.001, "ok", 280 + 10 * k, 0.97, 0));
    runs.push_back(givenFit(0.8, 1e4, 1.5, seed, 1 / 4.15, 0.002, "ok", 604 + 10 * k, 0.98, 0));
    runs.push_back(givenFit(0.8, 100, 1.5, seed, 1 / 4.4, 0.003, "ok", 640 + 10 * k, 0.99, 0));
    runs.push_back(givenFit(0.8, 1e4, 1.25, seed, 1 / 6.5, 0.004, "unresolved", NAN, NAN, 1200 * (1 + 0.6 * k)));
    runs.push_back(givenFit(0.8, 1.0, 1.5, seed, 1 / 2.0, 0.005, "unresolved", NAN, NAN, 100 * (1 + 0.6 * k)));
  }
  const auto figures = paperFigures(runs);
  int checked = 0;
  for (const char* name : {"fig4_strength.png", "fig6_tau_vs_inverse_mobility.png", "fig9_10_inertia.png"}) {
    const Figure* f = find(figures, name);
    ASSERT_NE(f, nullptr) << name;
    bool any = false;
    for (const Panel& p : f->panels)
      for (const Series& s : p.series) {
        if (s.label.find("lower bound") == std::string::npos) continue;
        any = true;
        EXPECT_TRUE(s.lowerBounds) << name << ": " << s.label;
        EXPECT_TRUE(s.yLow.empty() && s.yHigh.empty()) << name << ": " << s.label << " has error bars";
      }
    EXPECT_TRUE(any) << name << ": no lower bound drawn";
    PlotLayout layout;
    const auto im = drawn(*f, std::string("bounds_") + name, &layout);
    ASSERT_TRUE(im) << name << ": " << im.error().message;
    for (const PlotLayout::Point& pt : layout.points) {
      const Panel& p = f->panels.at(pt.panel);
      if (p.series.at(pt.series).label.find("lower bound") == std::string::npos) continue;
      ++checked;
      const int cx = static_cast<int>(std::lround(pt.x)), cy = static_cast<int>(std::lround(pt.y));
      auto inLegend = [&](int x, int y) {  // a legend may sit below a bound, clear of it
        for (const PlotLayout::Legend& l : layout.legends)
          if (l.panel == pt.panel && x >= l.box.x0 - 2 && x <= l.box.x1 + 2 && y >= l.box.y0 - 2 &&
              y <= l.box.y1 + 2)
            return true;
        return false;
      };
      int below = 0, caps = 0, arrow = 0;
      for (int dy = 11; dy <= 48; ++dy) {
        for (int dx = -7; dx <= 7; ++dx) {
          const int x = cx + dx, y = std::min(cy + dy, im->height - 1);
          below += !inLegend(x, y) && chromatic(*im, x, y);
        }
        if (cy - dy < 0) continue;
        for (int dx : {-7, -6, 6, 7}) caps += chromatic(*im, cx + dx, cy - dy);
        if (dy <= 24) arrow += chromatic(*im, cx, cy - dy);
      }
      const std::string at = " (" + std::to_string(cx) + ", " + std::to_string(cy) + ")";
      EXPECT_EQ(below, 0) << name << ": ink below the lower bound at" << at;
      EXPECT_EQ(caps, 0) << name << ": a whisker cap above the lower bound at" << at;
      EXPECT_GE(arrow, 10) << name << ": no arrow above the lower bound at" << at;
    }
  }
  EXPECT_EQ(checked, 2 + 2 + 2);  // two bounds in Fig. 4's τ panel, Fig. 6, Figs. 9-10's τ panel
}

}  // namespace
}  // namespace rubble::render::plot
