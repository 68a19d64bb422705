// A fit the data cannot support is worded the same way by every output (docs/OBSERVABLES.md):
// summary.json, report.md/report.json and compare's table say "τ ≳ L, Ψ∞ not determined" and
// hold no Ψ∞ or τ. The series: the first 20 quakes of the reference scene (scripts/demo), which
// used to be printed as "Ψ∞ = −0.033 ± 0.002, τ = 10 ± 2".

#include <gtest/gtest.h>

#include <cmath>
#include <string>

#include "../test_worlds.h"
#include "scenes/piles.h"
#include "sim/analysis/compare_table.h"
#include "sim/io/report_files.h"
#include "sim/io/run_directory.h"
#include "sim/io/scene_io.h"
#include "sim/io/summary.h"

namespace rubble::sim {
namespace {

std::vector<SeriesRow> demoSeries() {
  const double psi[] = {-0.06219, -0.05886, -0.05585, -0.05312, -0.04877, -0.04786, -0.04830,
                        -0.04777, -0.04621, -0.04566, -0.04277, -0.04398, -0.04239, -0.04139,
                        -0.04052, -0.03887, -0.04072, -0.03855, -0.03613, -0.03668, -0.03598};
  std::vector<SeriesRow> rows;
  for (std::size_t q = 0; q < std::size(psi); ++q) {
    SeriesRow r;
    r.quake = static_cast<std::int64_t>(q);
    r.bigPsi = psi[q];
    rows.push_back(r);
  }
  return rows;
}

std::vector<SeriesRow> rowsOf(const std::vector<double>& psi) {
  std::vector<SeriesRow> rows;
  for (std::size_t q = 0; q < psi.size(); ++q) {
    SeriesRow r;
    r.quake = static_cast<std::int64_t>(q);
    r.bigPsi = psi[q];
    rows.push_back(r);
  }
  return rows;
}

TEST(FitOutputs, ASeriesStartingAwayFromZeroIsNeverShownInThePapersForm) {
  // Ψ starts at 0.04 (the collapsed pile) and climbs as a straight line, 0.0008 per quake, with
  // a small wiggle: no saturation in the data. The paper's form, pinned to Ψ(0) = 0, jumps
  // 0 → 0.04 in the first quakes and once passed that jump for a determined fast rise
  // (docs/results/fig4 T_S = 1.25 s seed 2: "Ψ∞ = 0.145, τ = 49"). The shown fit is the free-Ψ0
  // form, whatever it says, and it determines nothing.
  std::vector<double> psi;
  for (int q = 0; q <= 150; ++q) psi.push_back(0.04 + 0.0008 * q + 0.001 * std::sin(0.9 * q));
  const RunAnalysis a = analyzeSeries(rowsOf(psi));
  EXPECT_NEAR(a.psiStart, 0.04, 1e-12);
  EXPECT_LT(a.psiScatter, 0.002);
  const ExponentialFit& f = shownFit(a);
  EXPECT_TRUE(f.withOffset);
  EXPECT_FALSE(f.ok()) << describeFit(f);
  EXPECT_FALSE(a.mobility.coversTau);  // no τ, so the mobility is over every row
}

TEST(FitOutputs, ASeriesStartingAtZeroIsShownInThePapersForm) {
  // Ψ(0) within the series' own scatter of 0: the paper's form, and here it is determined.
  std::vector<double> psi;
  for (int q = 0; q <= 300; ++q)
    psi.push_back(0.5 * (1 - std::exp(-q / 40.0)) + 0.003 * std::sin(2.1 * q + 0.3));
  const RunAnalysis a = analyzeSeries(rowsOf(psi));
  const ExponentialFit& f = shownFit(a);
  EXPECT_FALSE(f.withOffset);
  ASSERT_TRUE(f.ok()) << describeFit(f);
  EXPECT_NEAR(f.tau, 40.0, 2.0);
  EXPECT_TRUE(a.mobility.coversTau);
  EXPECT_EQ(a.mobility.quakes, static_cast<int>(std::ceil(f.tau)));
}

TEST(FitOutputs, TheShownFitOfTheDemoIsTheUnresolvedOffsetForm) {
  const RunAnalysis a = analyzeSeries(demoSeries());
  const ExponentialFit& f = shownFit(a);
  EXPECT_TRUE(f.withOffset);  // Ψ0 = −0.06 is far from 0
  EXPECT_TRUE(f.unresolved()) << f.status << ": " << f.reason;
  EXPECT_GE(f.tauLow, 1.0);
  EXPECT_EQ(describeFit(f).rfind("τ ≳ ", 0), 0u) << describeFit(f);
}

TEST(FitOutputs, SummaryJsonSaysNotDetermined) {
  auto world = testing::made(scenes::smallPile(20));
  const Json j = summaryJson(*world, demoSeries(), RunTiming{}, "completed", "");
  const Json& fit = j["analysis"]["psi_fit_offset"];
  EXPECT_EQ(j["analysis"]["shown_fit"], "psi_fit_offset");
  EXPECT_EQ(fit["status"], "unresolved");
  EXPECT_EQ(fit["shown_as"].get<std::string>().rfind("τ ≳ ", 0), 0u) << fit.dump();
  EXPECT_FALSE(fit.contains("psi_inf")) << fit.dump();
  EXPECT_FALSE(fit.contains("tau")) << fit.dump();
  EXPECT_TRUE(fit["tau_lower_bound"].is_number());
}

// A run record of the demo series, as loadRun would give it.
RunRecord demoRecord(const std::string& label) {
  RunRecord r;
  r.dir = "runs/" + label;
  r.label = label;
  r.series = demoSeries();
  r.analysis = analyzeSeries(r.series);
  return r;
}

TEST(FitOutputs, TheReportSaysNotDetermined) {
  const RunRecord r = demoRecord("demo");
  const std::string md = reportMarkdown({r}, {});
  EXPECT_NE(md.find("| unresolved | not determined | ≳ "), std::string::npos) << md;
  const Json j = parseJson(reportJson({r}), "report.json").value();
  EXPECT_EQ(j["runs"][0]["fit_status"], "unresolved");
  EXPECT_FALSE(j["runs"][0].contains("psi_inf"));
  EXPECT_TRUE(j["runs"][0]["tau_lower_bound"].is_number());
}

TEST(FitOutputs, TheReportNamesEveryDepartureAndThePapersLawHasNone) {
  // A departure's run must never be read as the paper's model: its row and its JSON name the
  // departure.* keys away from their defaults; the paper's law has "—" and an empty list.
  const RunRecord paper = demoRecord("paper");
  RunRecord damped = demoRecord("damped");
  damped.scene.departure.torqueDamping = 0.7;
  damped.scene.departure.slideReset = true;
  EXPECT_TRUE(sceneDepartures(paper.scene).empty());
  const std::vector<std::string> d = sceneDepartures(damped.scene);
  ASSERT_EQ(d.size(), 2u);
  EXPECT_EQ(d[0], "departure.torque_damping = 0.7");
  EXPECT_EQ(d[1], "departure.slide_reset = true");
  const std::string md = reportMarkdown({paper, damped}, {});
  EXPECT_NE(md.find("| departure |"), std::string::npos) << md;
  EXPECT_NE(md.find(" | — |\n| damped"), std::string::npos) << md;
  EXPECT_NE(md.find("| torque_damping = 0.7, slide_reset = true |"), std::string::npos) << md;
  const Json j = parseJson(reportJson({paper, damped}), "report.json").value();
  EXPECT_TRUE(j["runs"][0]["departures"].empty());
  EXPECT_EQ(j["runs"][1]["departures"][0], "departure.torque_damping = 0.7");
}

TEST(FitOutputs, TheComparisonHasNoPsiInfButALowerBound) {
  CompareRun run;
  run.backend = "soft";
  run.series = demoSeries();
  run.analysis = analyzeSeries(run.series);
  const CompareTable t = buildCompareTable({run}, {"soft"}, {1}, 20, {0, 20});
  bool sawPsiInf = false, sawBound = false;
  for (const CompareMetric& m : t.metrics) {
    if (m.key == "psi_inf" || m.key == "tau") {
      sawPsiInf = true;
      EXPECT_TRUE(std::isnan(m.perBackend[0].mean)) << m.key;
    }
    if (m.key == "tau_lower_bound") {
      sawBound = true;
      EXPECT_GE(m.perBackend[0].mean, 1.0);
    }
  }
  EXPECT_TRUE(sawPsiInf);
  EXPECT_TRUE(sawBound);
}

}  // namespace
}  // namespace rubble::sim
