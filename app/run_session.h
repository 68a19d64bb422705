#pragma once
// One run: a World stepped quake by quake into a run directory (DESIGN.md §5): scene.toml,
// series.csv, summary.json, checkpoint.bin, log.txt. Resumable, interruptible, atomic writes.

#include <cstdint>
#include <string>
#include <vector>

#include "app/frame_recorder.h"
#include "sim/result.h"
#include "sim/scene.h"
#include "sim/analysis/series.h"

namespace rubble::app {

struct RunRequest {
  sim::SceneDef scene;              ///< resolved scene (ignored on resume: the checkpoint's wins)
  std::string sceneSource;          ///< where the scene came from, for the log
  std::string outDir;               ///< run directory
  std::int64_t quakes = 50;         ///< quakes to run (total, counting those already done)
  bool resume = false;              ///< continue from outDir/checkpoint.bin
  bool force = false;               ///< replace an existing run directory's files
  double checkpointSeconds = 10.0;  ///< wall time between checkpoints
  bool progress = true;             ///< draw a progress bar when stderr is a terminal
  FramePlan frames;                 ///< trajectory frames to record (ignored on resume: the
                                    ///< trajectory's stored plan wins)
};

struct RunOutcome {
  bool completed = false;    ///< reached the requested quakes
  bool interrupted = false;  ///< stopped by a signal after checkpointing
  std::string failure;       ///< health failure message, "" if none
  std::vector<sim::SeriesRow> series;
  double wallSeconds = 0.0;  ///< this invocation's stepping time
  std::int64_t steps = 0;    ///< steps this invocation integrated
  double usPerStep() const { return steps ? 1e6 * wallSeconds / static_cast<double>(steps) : 0; }
};

/// Runs (or resumes) and writes the run directory. Errors: bad directory, checkpoint, I/O.
sim::Result<RunOutcome> executeRun(const RunRequest& request);

/// Standard file names inside a run directory.
struct RunFiles {
  explicit RunFiles(std::string dir) : dir(std::move(dir)) {}
  std::string dir;
  std::string scene() const { return dir + "/scene.toml"; }
  std::string series() const { return dir + "/series.csv"; }
  std::string summary() const { return dir + "/summary.json"; }
  std::string checkpoint() const { return dir + "/checkpoint.bin"; }
  std::string log() const { return dir + "/log.txt"; }
  std::string trajectory() const { return dir + "/trajectory.bin"; }
};

}  // namespace rubble::app
