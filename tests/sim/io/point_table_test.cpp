#include "sim/io/point_table.h"

#include <gtest/gtest.h>

#include <cmath>

namespace rubble::sim {
namespace {

RunRecord run(double mu, std::uint64_t seed, double dSmall, bool fitOk, double psiInf) {
  RunRecord r;
  r.dir = "runs/mu" + std::to_string(mu) + "-" + std::to_string(seed);
  r.scene.contact.mu = mu;
  r.scene.init.seed = seed;
  r.analysis.mobility.dSmall = dSmall;
  r.analysis.fit.status = fitOk ? "ok" : "no-trend";
  r.analysis.fit.psiInf = psiInf;
  r.analysis.fit.tau = 100.0;
  r.analysis.offsetFit.status = "no-trend";
  return r;
}

TEST(PointTable, SeedsOfOnePointGiveMeanAndStandardError) {
  const std::vector<RunRecord> runs = {run(0.3, 1, 1.0, true, 0.5), run(0.8, 1, 4.0, true, 0.9),
                                       run(0.3, 2, 3.0, true, 0.7), run(0.8, 2, 4.0, false, 0.0),
                                       run(0.3, 3, 5.0, true, 0.6)};
  const auto points = groupByPoint(runs);
  ASSERT_EQ(points.size(), 2u);
  EXPECT_EQ(points[0].label, "mu = 0.3");
  EXPECT_EQ(points[1].label, "mu = 0.8");
  EXPECT_EQ(points[0].seeds, (std::vector<std::uint64_t>{1, 2, 3}));
  // d̄_s of mu = 0.3: 1, 3, 5 → mean 3, sd 2, se 2/√3.
  EXPECT_EQ(points[0].dSmall.n, 3);
  EXPECT_DOUBLE_EQ(points[0].dSmall.mean, 3.0);
  EXPECT_NEAR(points[0].dSmall.standardError(), 2.0 / std::sqrt(3.0), 1e-12);
  // Ψ∞ of mu = 0.3, every seed determined: 0.5, 0.7, 0.6 → mean 0.6, sd 0.1, se 0.1/√3.
  EXPECT_EQ(points[0].psiInf.n, 3);
  EXPECT_EQ(points[0].fitsDetermined, 3);
  EXPECT_NEAR(points[0].psiInf.mean, 0.6, 1e-12);
  EXPECT_NEAR(points[0].psiInf.standardError(), 0.1 / std::sqrt(3.0), 1e-12);
  const std::string md = pointTableMarkdown(points);
  EXPECT_NE(md.find("| mu = 0.3 | 3 | 0.6 ± 0.058 (3) |"), std::string::npos) << md;
}

TEST(PointTable, APointWithSomeSeedUndeterminedIsUndetermined) {
  // mu = 0.8: seed 1's fit is determined (0.9), seed 2's is not. Seed 1 alone would stand for
  // the point only because it plateaued within its run: no mean, and the count is said.
  const std::vector<RunRecord> runs = {run(0.8, 1, 4.0, true, 0.9), run(0.8, 2, 4.0, false, 0.0),
                                       run(0.8, 3, 4.0, true, 0.8)};
  const auto points = groupByPoint(runs);
  ASSERT_EQ(points.size(), 1u);
  EXPECT_EQ(points[0].psiInf.n, 0);
  EXPECT_EQ(points[0].tau.n, 0);
  EXPECT_EQ(points[0].fitsDetermined, 2);
  EXPECT_EQ(points[0].dSmall.n, 3);  // the mobility is still over every seed
  const std::string md = pointTableMarkdown(points);
  EXPECT_NE(md.find("| all runs | 3 | undetermined (2 of 3 seeds) | undetermined (2 of 3 seeds) |"),
            std::string::npos)
      << md;
  const std::string csv = pointTableCsv(points);
  EXPECT_NE(csv.find("\"all runs\",3,0,,,0,,,3,4,0,"), std::string::npos) << csv;
}

TEST(PointTable, APointWithoutAnyFitIsUndetermined) {
  const auto points = groupByPoint({run(0.5, 1, 1.0, false, 0.0), run(0.5, 2, 1.0, false, 0.0)});
  ASSERT_EQ(points.size(), 1u);
  EXPECT_EQ(points[0].psiInf.n, 0);
  EXPECT_NE(pointTableMarkdown(points).find("| all runs | 2 | undetermined | undetermined |"),
            std::string::npos);
}

// A figure's point label writes its numbers as a scientist does (Fig. 6 printed
// "inertia_scale = 10000.0"), while the tables keep the scene file's text, which names the key's
// value exactly.
TEST(PointTable, AFigureLabelWritesNumbersAsAScientistDoes) {
  std::vector<RunRecord> runs = {run(0.8, 1, 1.0, true, 0.5), run(0.8, 1, 1.0, true, 0.5),
                                 run(0.8, 1, 1.0, true, 0.5), run(0.4, 1, 1.0, true, 0.5)};
  runs[0].scene.grains.inertiaScale = 1e4;
  runs[0].scene.quake.duration = 1.25;
  runs[1].scene.grains.inertiaScale = INFINITY;
  runs[1].scene.quake.duration = 1.5;
  runs[2].scene.grains.inertiaScale = 0.01;
  runs[2].scene.quake.duration = 1.75;
  runs[3].scene.grains.inertiaScale = 25000.0;
  runs[3].scene.quake.duration = 1.75;
  const auto points = groupByPoint(runs);
  ASSERT_EQ(points.size(), 4u);
  EXPECT_EQ(points[0].label, "inertia_scale = 10000.0, mu = 0.8, duration = 1.25");  // the table's
  EXPECT_EQ(pointLabel(points[0], {"mu"}, LabelNumbers::Readable), "inertia_scale = 10⁴, duration = 1.25");
  EXPECT_EQ(pointLabel(points[1], {"mu"}, LabelNumbers::Readable), "inertia_scale = ∞, duration = 1.5");
  EXPECT_EQ(pointLabel(points[2], {}, LabelNumbers::Readable),
            "inertia_scale = 0.01, mu = 0.8, duration = 1.75");
  EXPECT_EQ(pointLabel(points[3], {"mu"}, LabelNumbers::Readable),
            "inertia_scale = 2.5×10⁴, duration = 1.75");
  EXPECT_EQ(pointLabel(points[0], {"mu"}, LabelNumbers::Readable, {{"inertia_scale", "J*"}}),
            "J* = 10⁴, duration = 1.25");
}

TEST(PointTable, ReadableValuesOfSceneTexts) {
  EXPECT_EQ(readableValue("10000.0"), "10⁴");
  EXPECT_EQ(readableValue("1000.0"), "10³");
  EXPECT_EQ(readableValue("100.0"), "100");
  EXPECT_EQ(readableValue("0.8"), "0.8");
  EXPECT_EQ(readableValue("1.25"), "1.25");
  EXPECT_EQ(readableValue("0.0"), "0");
  EXPECT_EQ(readableValue("0.001"), "10⁻³");
  EXPECT_EQ(readableValue("0.0025"), "0.0025");
  EXPECT_EQ(readableValue("1e-05"), "10⁻⁵");
  EXPECT_EQ(readableValue("3e-05"), "3×10⁻⁵");
  EXPECT_EQ(readableValue("1e+20"), "10²⁰");
  EXPECT_EQ(readableValue("-0.5"), "−0.5");
  EXPECT_EQ(readableValue("inf"), "∞");
  EXPECT_EQ(readableValue("-inf"), "−∞");
  EXPECT_EQ(readableValue("true"), "true");
  EXPECT_EQ(readableValue("\"auto\""), "\"auto\"");
  EXPECT_EQ(readableValue("1"), "1");
}

}  // namespace
}  // namespace rubble::sim
