#pragma once
// `rubble compare` as one call: every backend run from the same initial grains of each seed (one
// ordinary run directory per backend × seed, through executeRun), then the comparison table and
// its files (sim/io/compare_files.h). Pictures are the caller's (render/).

#include <cstdint>
#include <functional>
#include <string>
#include <vector>

#include "sim/analysis/compare_table.h"
#include "sim/io/run_loop.h"
#include "sim/result.h"
#include "sim/scene.h"

namespace rubble::sim {

struct ComparisonRequest {
  SceneDef scene;                     ///< every run's scene but backend and seed
  std::string sceneSource;            ///< the scene file, for the tables
  std::string command;                ///< the command line, for the tables
  std::vector<std::string> backends;  ///< first = the reference of the differences
  int seeds = 3;                      ///< init.seed, init.seed + 1, …
  std::int64_t quakes = 100;          ///< quakes per run
  std::vector<std::int64_t> at;       ///< quakes at which the table lists Ψ
  std::string outDir;                 ///< comparison directory; runs in outDir/runs/
  bool force = false;                 ///< replace the runs and tables
  bool resume = false;                ///< continue the runs (e.g. to more quakes)
};

struct ComparisonOutcome {
  std::vector<std::uint64_t> seeds;
  std::vector<CompareRun> runs;  ///< in seed, then backend order
  CompareTable table;
  std::string markdown;                    ///< compare.md as written
  std::vector<std::string> firstSeedRuns;  ///< run directories of the first seed
  bool interrupted = false;                ///< stopped by RunHooks::stop
  bool failed = false;                     ///< a run failed a health check
};

/// Hex FNV-1a of the initial grains a seed gives (radii, positions, angles): the same for every
/// backend, since placement never enters one.
std::string initialGrainHash(const SceneDef& scene);

/// Runs (or resumes) the comparison and writes compare.md, compare.json, psi.csv and
/// psi_stats.csv. `onRunStart` hears "run k/n: backend, seed -> dir" before each run.
Result<ComparisonOutcome> runComparison(
    const ComparisonRequest& request, const RunHooks& hooks = {},
    const std::function<void(const std::string&)>& onRunStart = {});

}  // namespace rubble::sim
