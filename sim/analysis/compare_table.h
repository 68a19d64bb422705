#pragma once
// The numbers of `rubble compare` (docs/BACKENDS.md): per-backend statistics over the seeds of
// each run's series and their paired differences. Pure functions: no runs, no files (those are
// sim/io/compare_files.h).

#include <cstdint>
#include <string>
#include <vector>

#include "sim/analysis/run_analysis.h"
#include "sim/analysis/seed_stats.h"
#include "sim/analysis/series.h"

namespace rubble::sim {

/// One run of a comparison: a backend from one seed's initial grains.
struct CompareRun {
  std::string backend;            ///< backend name: "soft", "box2d"
  std::uint64_t seed = 1;         ///< init.seed of the run
  std::string dir;                ///< its run directory
  std::vector<SeriesRow> series;  ///< rows 0..N (row 0 = after the collapse)
  RunAnalysis analysis;           ///< of `series` (analyzeSeries), computed once
  double wallSeconds = 0.0;       ///< stepping wall time of this invocation [s]
  std::int64_t periodsTimed = 0;  ///< periods integrated in wallSeconds (0: none timed)
  std::int64_t steps = 0;         ///< steps integrated in wallSeconds
  std::string failure;            ///< health failure, "" if none
};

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

/// Builds the table from the runs (any order); `atQuakes` are the quakes at which Ψ is listed.
CompareTable buildCompareTable(const std::vector<CompareRun>& runs,
                               const std::vector<std::string>& backends,
                               const std::vector<std::uint64_t>& seeds, std::int64_t quakes,
                               const std::vector<std::int64_t>& atQuakes);

/// Ψ of `run` at `quake`, NaN when the run has no row there.
double psiAt(const CompareRun& run, std::int64_t quake);

}  // namespace rubble::sim
