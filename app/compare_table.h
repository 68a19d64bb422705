#pragma once
// The numbers of `rubble compare` (DESIGN.md §4, docs/BACKENDS.md): per-backend statistics over
// seeds of each run's series, their differences, and the files that carry them (compare.md,
// compare.json, psi.csv, psi_stats.csv; docs/FORMATS.md). Pure functions: no runs, no I/O.

#include <cstdint>
#include <string>
#include <vector>

#include "sim/analysis/series.h"

namespace rubble::app {

/// One run of a comparison: a backend from one seed's initial grains.
struct CompareRun {
  std::string backend;                 ///< backend name: "soft", "box2d"
  std::uint64_t seed = 1;              ///< init.seed of the run
  std::string dir;                     ///< its run directory
  std::vector<sim::SeriesRow> series;  ///< rows 0..N (row 0 = after the collapse)
  double wallSeconds = 0.0;            ///< stepping wall time of this invocation [s]
  std::int64_t periodsTimed = 0;       ///< periods integrated in wallSeconds (0: none timed)
  std::int64_t steps = 0;              ///< steps integrated in wallSeconds
  std::string failure;                 ///< health failure, "" if none
};

/// Mean and spread of one quantity over the seeds of one backend (NaN values are left out).
struct SeedStats {
  std::vector<double> values;   ///< per seed, in seed order (NaN where not available)
  int n = 0;                    ///< finite values
  double mean = 0.0;            ///< NaN when n == 0
  double sd = 0.0;              ///< sample standard deviation (n - 1); 0 when n < 2
  double min = 0.0, max = 0.0;  ///< range of the finite values
};
/// Statistics of per-seed values.
SeedStats seedStats(const std::vector<double>& values);

/// One row of the comparison table.
struct CompareMetric {
  std::string key;                    ///< JSON key: "psi_at_100", "seconds_per_quake"
  std::string label;                  ///< markdown label: "Ψ at quake 100"
  std::string unit;                   ///< "", "s", "J"
  std::vector<SeedStats> perBackend;  ///< in CompareTable::backends order
};

/// The whole table: backends side by side, first backend the reference of the differences.
struct CompareTable {
  std::vector<std::string> backends;
  std::vector<std::uint64_t> seeds;
  std::int64_t quakes = 0;
  std::vector<CompareMetric> metrics;
};

/// Paired difference of another backend from the reference: both run from the same initial
/// grains of each seed, so per seed d_s = other_s - reference_s, and over the seeds with both
/// values Δ = mean d_s, sd of d_s, and z = Δ / (sd / √n), the paired t statistic (NaN when
/// n < 2 or sd = 0).
struct Difference {
  double delta = 0.0;  ///< mean paired difference (NaN with no pair)
  double sd = 0.0;     ///< sample sd of the paired differences
  int n = 0;           ///< seeds with both values
  double z = 0.0;      ///< Δ / (sd/√n)
};
Difference difference(const SeedStats& reference, const SeedStats& other);

/// Builds the table from the runs (any order); `atQuakes` are the quakes at which Ψ is listed.
CompareTable buildCompareTable(const std::vector<CompareRun>& runs,
                               const std::vector<std::string>& backends,
                               const std::vector<std::uint64_t>& seeds, std::int64_t quakes,
                               const std::vector<std::int64_t>& atQuakes);

/// Where a comparison came from, for the headers of its files.
struct CompareContext {
  std::string scene;                       ///< scene name
  std::string sceneSource;                 ///< scene file
  std::string command;                     ///< the command line
  std::vector<std::string> initialHashes;  ///< per seed: hash of the initial grains (hex)
};

/// compare.md: the table, one column per backend (mean ± sd), then each paired difference and z.
std::string compareMarkdown(const CompareTable& table, const CompareContext& context,
                            const std::vector<CompareRun>& runs);
/// compare.json: the same numbers, with per-seed values and the run list.
std::string compareJson(const CompareTable& table, const CompareContext& context,
                        const std::vector<CompareRun>& runs);
/// psi.csv: quake,backend,seed,Psi for every row of every run.
std::string psiLongCsv(const std::vector<CompareRun>& runs);
/// psi_stats.csv: quake, then per backend mean, sd, min, max of Ψ over seeds.
std::string psiStatsCsv(const std::vector<CompareRun>& runs,
                        const std::vector<std::string>& backends, std::int64_t quakes);

}  // namespace rubble::app
