#pragma once
// One run: a World stepped quake by quake into a run directory (docs/FORMATS.md): scene.toml,
// series.csv, summary.json, checkpoint.bin, trajectory.bin, log.txt. Resumable, interruptible,
// every write atomic. The library call behind `rubble run`, `compare`, sweeps and the viewer;
// what a terminal shows (progress bar, signals) is the caller's, through RunHooks.

#include <atomic>
#include <cstdint>
#include <functional>
#include <string>
#include <vector>

#include "sim/analysis/series.h"
#include "sim/io/frame_plan.h"
#include "sim/io/run_estimate.h"
#include "sim/result.h"
#include "sim/scene.h"
#include "sim/step_profile.h"

namespace rubble::sim {

class World;

struct RunRequest {
  SceneDef scene;                   ///< resolved scene (on resume the checkpoint's wins; see
                                    ///< sceneMustMatch)
  std::string sceneSource;          ///< where the scene came from, for the log
  std::string outDir;               ///< run directory
  std::int64_t quakes = 50;         ///< quakes to run (total, counting those already done)
  bool resume = false;              ///< continue from outDir/checkpoint.bin
  bool force = false;               ///< replace an existing run directory's files
  bool ignoreEstimate = false;      ///< run even when the estimate exceeds what the machine
                                    ///< has (--force; sim/io/run_estimate.h)
  bool sceneMustMatch = false;      ///< on resume, refuse when `scene` differs from the
                                    ///< checkpoint's (compare --resume --set would otherwise
                                    ///< record physics the runs do not have)
  double checkpointSeconds = 10.0;  ///< wall time between checkpoints
  FramePlan frames;                 ///< trajectory frames to record (ignored on resume: the
                                    ///< trajectory's stored plan wins)
  bool profile = false;             ///< time every stage (World::setProfiling); RunOutcome::profile
  int threads = -1;                 ///< soft backend's threads (-1: the scene's soft.threads; on
                                    ///< resume, the checkpoint's); the same bits for any number
};

/// What the caller hears while the run goes on.
struct RunHooks {
  /// After every period end's row (progress displays); `world` is at that period end.
  std::function<void(const SeriesRow& row, const World& world)> onPeriodEnd;
  /// A warning worth showing (a time step close to its limit).
  std::function<void(const std::string& message)> onWarning;
  /// What the run will cost, before it makes any grain (a resume: once the checkpoint is read).
  std::function<void(const RunEstimate& estimate)> onEstimate;
  /// Right before the first step, when the setup (making or reading the pile, the checks, the
  /// files) is done: from here on `stop` is polled.
  std::function<void()> onStepping;
  /// Set (e.g. by a signal handler) to stop. Polled before every step, so a run of any size
  /// stops within one step: it keeps the checkpoint of its last period end (writing it if it
  /// is not on disk yet), writes summary.json with status "interrupted" and returns.
  const std::atomic<bool>* stop = nullptr;
};

struct RunOutcome {
  bool completed = false;         ///< reached the requested quakes
  bool interrupted = false;       ///< stopped by RunHooks::stop (files consistent, resumable)
  std::string failure;            ///< health failure message, "" if none
  bool checkpointed = false;      ///< checkpoint.bin holds a period end of this run
  std::vector<SeriesRow> series;  ///< every row, those of earlier invocations included
  std::int64_t resumedRows = 0;   ///< rows that were already there (resume)
  double wallSeconds = 0.0;       ///< this invocation's stepping time
  std::int64_t steps = 0;         ///< steps this invocation integrated
  double usPerStep() const { return steps ? 1e6 * wallSeconds / static_cast<double>(steps) : 0; }
  StepProfile profile;  ///< stage times of this invocation, when RunRequest::profile
};

/// Runs (or resumes) and writes the run directory. Errors: bad directory, checkpoint, I/O.
Result<RunOutcome> executeRun(const RunRequest& request, const RunHooks& hooks = {});

}  // namespace rubble::sim
