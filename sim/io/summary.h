#pragma once
// summary.json of a run directory (docs/FORMATS.md): status, parameters, R_ast, the fits and
// analysis, timing and health, written at every checkpoint and at the end; and read back.

#include <cstdint>
#include <string>
#include <vector>

#include "sim/analysis/series.h"
#include "sim/io/json.h"
#include "sim/result.h"

namespace rubble::sim {

class World;

/// What one invocation of the run loop did, for the summary.
struct RunTiming {
  double wallSeconds = 0.0;  ///< this invocation's stepping time [s]
  std::int64_t steps = 0;    ///< steps it integrated
  double usPerStep() const { return steps ? 1e6 * wallSeconds / static_cast<double>(steps) : 0; }
};

/// The summary of `world`'s run; `status` is completed | running | interrupted | failed.
Json summaryJson(const World& world, const std::vector<SeriesRow>& series, const RunTiming& timing,
                 const std::string& status, const std::string& failure);

/// The parts of a summary that other commands read back.
struct RunSummary {
  std::string status;   ///< completed | running | interrupted | failed
  std::string failure;  ///< why it failed, "" otherwise
  RunTiming timing;     ///< of the invocation that wrote it
  std::int64_t quakesDone = 0;
};
/// Reads DIR/summary.json.
Result<RunSummary> readSummary(const std::string& path);

/// Rewrites RUN/summary.json's "analysis" (fits, mobility, α_S, lobes) from RUN/series.csv with
/// this build's analysis, keeping every other key as the run wrote it, and records the rewrite
/// ("analysis_by"): for runs made by an older binary whose fit rule has since changed. The file is
/// replaced atomically; a missing or damaged summary or series is an error and nothing is written.
Status refitSummary(const std::string& runDir);

}  // namespace rubble::sim
