#pragma once
// What a run will cost before it starts (docs/RELIABILITY.md, "Estimates"): memory, disk and
// wall time from the scene and the recording plan alone (no grain is made, so a scene of 10^7
// grains is judged in microseconds), and what this machine offers. `rubble run` prints the
// estimate and refuses a run that does not fit unless --force; `rubble check` prints it too.
//
// The rates are measured, not derived (docs/PERFORMANCE.md's machine, build/rubble, Release):
// peak resident memory is 78 MB + 600 B per grain (/usr/bin/time -f %M on 10^4, 10^5 and 4·10^5
// grains: 84, 136 and 314 MB); a step costs 18 ns per grain (soft: the 1000-grain reference run,
// 17.8 µs per step) or 690 ns per grain (box2d: 688 µs per step, docs/BACKENDS.md).
// tests/sim/io/run_estimate_test.cpp holds the memory figure to a measured run.

#include <cstdint>
#include <string>

#include "sim/io/frame_plan.h"
#include "sim/scene.h"

namespace rubble::sim {

/// The cost of running a scene to `quakes` quakes.
struct RunEstimate {
  std::int64_t grains = 0;            ///< n_large + n_small
  std::int64_t steps = 0;             ///< steps still to integrate
  std::uint64_t memoryBytes = 0;      ///< peak resident memory [B]
  std::uint64_t checkpointBytes = 0;  ///< one checkpoint.bin [B]
  std::uint64_t trajectoryBytes = 0;  ///< trajectory.bin at the end [B] (0 with no frames)
  std::uint64_t frameBytes = 0;       ///< one frame of it [B]
  std::uint64_t diskBytes = 0;        ///< the run directory at its largest [B] (two
                                      ///< checkpoints while one replaces the other)
  double secondsPerStep = 0.0;        ///< wall time per step [s]
  double seconds() const { return secondsPerStep * static_cast<double>(steps); }
  /// Three lines for a terminal: memory, disk (trajectory per frame), time.
  std::string text() const;
};

/// The estimate for `scene` run to `quakes` quakes with `plan`, of whose periods 0..quakes the
/// first `periodsDone` are done (a resume: the rows already in series.csv). Pure: nothing is
/// allocated in proportion to the grains.
RunEstimate estimateRun(const SceneDef& scene, std::int64_t quakes, const FramePlan& plan,
                        std::int64_t periodsDone = 0);

/// What this machine offers a run in `dir` (or the nearest existing parent of it).
struct MachineLimits {
  std::uint64_t memoryBytes = 0;  ///< available memory: MemAvailable, capped by the cgroup's
                                  ///< memory.max and by RLIMIT_AS/RLIMIT_DATA [B]
  std::uint64_t diskBytes = 0;    ///< free space for an unprivileged writer [B]
  std::uint64_t fileBytes = 0;    ///< largest file this process may write, RLIMIT_FSIZE [B]
  std::string memorySource;       ///< which limit set memoryBytes ("MemAvailable", …)
};
/// Probes /proc/meminfo, the cgroup, the resource limits and statvfs(dir).
MachineLimits probeMachine(const std::string& dir);

/// "" when the estimate fits the machine; otherwise why not, naming both numbers and --force.
std::string whyItDoesNotFit(const RunEstimate& estimate, const MachineLimits& machine);

/// Bytes as a person reads them: "812 kB", "3.1 GB".
std::string formatBytes(std::uint64_t bytes);

}  // namespace rubble::sim
