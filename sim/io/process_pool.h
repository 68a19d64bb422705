#pragma once
// A pool of child processes (the local side of `rubble sweep --jobs N`): runs commands, at most
// N at once, each with its stdout and stderr appended to its own log file, and reports every
// start and end. Processes, not threads: a job that crashes takes nothing else with it.

#include <atomic>
#include <cstddef>
#include <functional>
#include <string>
#include <vector>

#include "sim/result.h"

namespace rubble::sim {

/// One command to run.
struct PoolTask {
  std::size_t id = 0;             ///< caller's number, passed back in events
  std::vector<std::string> argv;  ///< argv[0] is the program's path
  std::string log;                ///< file that receives stdout and stderr (appended)
};

/// A task started (exitCode unset) or ended.
struct PoolEvent {
  bool finished = false;
  std::size_t id = 0;
  int exitCode = 0;  ///< exit status, or 128 + signal when killed
};

/// Runs every task, `slots` at a time, in order; calls `onEvent` from this thread after each
/// start and end. Once `*stop` is set (by a signal handler) no task starts any more and the
/// running ones get one SIGINT (rubble's runs checkpoint on it; each task has its own process
/// group, so a terminal's Ctrl-C reaches them only this way); returns once all have ended.
/// A task that cannot be started is an error.
Status runProcessPool(const std::vector<PoolTask>& tasks, int slots,
                      const std::function<void(const PoolEvent&)>& onEvent,
                      const std::atomic<bool>* stop = nullptr);

}  // namespace rubble::sim
