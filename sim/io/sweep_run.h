#pragma once
// Running a sweep as library calls (docs/CAMPAIGNS.md): preparing its directory from a sweep
// file (or reopening it to resume), one job in this process (what `rubble sweep --task K` and
// every Slurm array task run), and what is done. `rubble sweep` is options and printing around
// these.

#include <cstddef>
#include <string>
#include <vector>

#include "sim/io/run_loop.h"
#include "sim/io/sweep_dir.h"
#include "sim/result.h"

namespace rubble::sim {

/// Creates DIR from the sweep file SPEC, or checks that a resumed DIR was made from the same
/// file and base scene; with an empty `specPath` reopens DIR to resume it. Errors: an unreadable
/// or invalid file, more than kMaxSweepJobs jobs without `force`, a DIR that already holds a
/// sweep (without `resume`) or a different one, a DIR that holds none to resume. `note` hears
/// "sweep 'NAME': N jobs in DIR" when the directory is new.
Result<SweepDir> prepareSweep(const std::string& specPath, const std::string& dir, bool resume,
                              bool force, std::string& note);

/// The jobs that are not done, in order.
std::vector<std::size_t> unfinishedJobs(const SweepDir& sweep);

/// How a job run in this process ended.
struct TaskOutcome {
  JobStatus status = JobStatus::Failed;  ///< Done, Failed or Interrupted
  std::string detail;                    ///< the wall time, or why it failed
};
/// Runs job `k` into its run directory (resumed from its checkpoint when it has one), keeping its
/// state file current; `say` hears one line when it starts. A job already done is not run again.
/// Errors: `k` out of range.
Result<TaskOutcome> runSweepTask(const SweepDir& sweep, std::size_t k, const RunHooks& hooks,
                                 const std::function<void(const std::string&)>& say);

/// Where a sweep stands.
struct SweepProgress {
  std::size_t counts[5] = {};  ///< jobs per JobStatus (Pending, Running, Done, Failed, Interrupted)
  std::vector<std::size_t> failed, unfinished;  ///< failed jobs; running or interrupted jobs
  std::size_t count(JobStatus s) const { return counts[static_cast<int>(s)]; }
};
/// Reads every job's state and rewrites results.csv from the finished ones.
Result<SweepProgress> sweepProgress(const SweepDir& sweep);

/// The last `n` lines of a text file, each indented by four spaces ("" when unreadable).
std::string lastLines(const std::string& file, int n);

}  // namespace rubble::sim
