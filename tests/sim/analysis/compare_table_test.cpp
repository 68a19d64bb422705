// The statistics and files of `rubble compare` on hand-made series (app/compare_table.h).

#include "sim/analysis/compare_table.h"

#include "sim/io/compare_files.h"

#include <gtest/gtest.h>

#include <cmath>
#include <string>

namespace rubble::sim {
namespace {

TEST(SeedStats, MeanSampleSdAndRangeSkippingNaN) {
  const SeedStats s = seedStats({1.0, 2.0, 3.0, 4.0});
  EXPECT_EQ(s.n, 4);
  EXPECT_DOUBLE_EQ(s.mean, 2.5);
  EXPECT_NEAR(s.sd, std::sqrt(5.0 / 3.0), 1e-15);  // Σ(x - 2.5)² = 5, over n - 1 = 3
  EXPECT_EQ(s.min, 1.0);
  EXPECT_EQ(s.max, 4.0);
  const SeedStats g = seedStats({1.0, NAN, 3.0});
  EXPECT_EQ(g.n, 2);
  EXPECT_DOUBLE_EQ(g.mean, 2.0);
  EXPECT_NEAR(g.sd, std::sqrt(2.0), 1e-15);
  EXPECT_EQ(g.values.size(), 3u);
  EXPECT_TRUE(std::isnan(seedStats({NAN}).mean));
  EXPECT_EQ(seedStats({7.0}).sd, 0.0);
}

TEST(SeedStats, DifferenceIsPairedBySeed) {
  // Per-seed differences 3, 4, 2: Δ = 3, sd 1, paired t = 3 / (1/√3). The seeds' own spread
  // (1 and 1) does not enter: the same grains start both runs of a seed.
  const Difference d = difference(seedStats({1, 2, 3}), seedStats({4, 6, 5}));
  EXPECT_DOUBLE_EQ(d.delta, 3.0);
  EXPECT_DOUBLE_EQ(d.sd, 1.0);
  EXPECT_EQ(d.n, 3);
  EXPECT_NEAR(d.z, 3.0 * std::sqrt(3.0), 1e-12);
  // A seed missing on either side drops out of the pairs.
  const Difference g = difference(seedStats({1, NAN, 3}), seedStats({2, 5, NAN}));
  EXPECT_EQ(g.n, 1);
  EXPECT_DOUBLE_EQ(g.delta, 1.0);
  EXPECT_TRUE(std::isnan(g.z));  // no spread known from one pair
}

CompareRun run(const std::string& backend, std::uint64_t seed, std::vector<double> psi, double wall,
               std::int64_t periods) {
  CompareRun r;
  r.backend = backend;
  r.seed = seed;
  r.wallSeconds = wall;
  r.periodsTimed = periods;
  r.steps = 100 * periods;
  for (std::size_t q = 0; q < psi.size(); ++q) {
    SeriesRow row;
    row.quake = static_cast<std::int64_t>(q);
    row.bigPsi = psi[q];
    row.contacts = 10 * static_cast<std::int64_t>(q);
    row.maxOverlap = 0.01 * static_cast<double>(q);
    r.series.push_back(row);
  }
  r.analysis = analyzeSeries(r.series);
  return r;
}

const CompareMetric& metric(const CompareTable& t, const std::string& key) {
  for (const auto& m : t.metrics)
    if (m.key == key) return m;
  ADD_FAILURE() << "no metric " << key;
  return t.metrics.front();
}

TEST(CompareTable, PerBackendStatisticsOverSeeds) {
  const std::vector<CompareRun> runs = {
      run("soft", 1, {0.0, 0.1, 0.2}, 4.0, 2), run("soft", 2, {0.0, 0.3, 0.4}, 6.0, 3),
      run("box2d", 1, {0.0, 0.2, 0.5}, 1.0, 2)};  // box2d seed 2 missing (failed to start)
  const CompareTable t = buildCompareTable(runs, {"soft", "box2d"}, {1, 2}, 2, {2});
  const CompareMetric& psi2 = metric(t, "psi_at_2");
  EXPECT_DOUBLE_EQ(psi2.perBackend[0].mean, 0.3);
  EXPECT_EQ(psi2.perBackend[1].n, 1);
  EXPECT_DOUBLE_EQ(psi2.perBackend[1].mean, 0.5);
  EXPECT_TRUE(std::isnan(psi2.perBackend[1].values[1]));
  // 4 s / 2 periods and 6 s / 3 periods.
  EXPECT_DOUBLE_EQ(metric(t, "seconds_per_quake").perBackend[0].mean, 2.0);
  // Per-quake averages leave out the collapse row: contacts of quakes 1 and 2 are 10 and 20.
  EXPECT_DOUBLE_EQ(metric(t, "contacts").perBackend[0].mean, 15.0);
  EXPECT_DOUBLE_EQ(metric(t, "max_overlap").perBackend[1].mean, 0.02);
  // Ψ over the last quakes (1–2 here): soft (0.15 + 0.35) / 2.
  EXPECT_DOUBLE_EQ(metric(t, "psi_last10").perBackend[0].mean, 0.25);

  const std::string md = compareMarkdown(t, {"s", "s.toml", "rubble compare s.toml", {}}, runs);
  EXPECT_NE(md.find("| quantity | soft | box2d | Δ box2d − soft (paired) | z |"), std::string::npos)
      << md;
  // Δ pairs seed 1 only (box2d seed 2 is missing): 0.5 − 0.2, not 0.5 − mean(0.2, 0.4).
  EXPECT_NE(md.find("| Ψ at quake 2 | 0.3 ± 0.14 | 0.5 | 0.3 | — |"), std::string::npos) << md;
  const std::string json = compareJson(t, {"s", "s.toml", "c", {}}, runs);
  EXPECT_NE(json.find("\"format\": \"rubble-compare\""), std::string::npos);
  EXPECT_NE(json.find("null"), std::string::npos);  // the missing seed
}

TEST(CompareTable, PsiFiles) {
  const std::vector<CompareRun> runs = {run("soft", 1, {0.0, 0.1}, 1, 1),
                                        run("soft", 2, {0.0, 0.3}, 1, 1)};
  EXPECT_EQ(psiLongCsv(runs),
            "quake,backend,seed,Psi\n0,soft,1,0\n1,soft,1,0.10000000000000001\n"
            "0,soft,2,0\n1,soft,2,0.29999999999999999\n");
  const std::string stats = psiStatsCsv(runs, {"soft"}, 1);
  EXPECT_EQ(stats.substr(0, stats.find('\n')), "quake,soft_mean,soft_sd,soft_min,soft_max");
  EXPECT_NE(stats.find("\n1,0.2,0.141421356,0.1,0.3\n"), std::string::npos) << stats;
}

}  // namespace
}  // namespace rubble::sim
