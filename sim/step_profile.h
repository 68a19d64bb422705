#pragma once
// Where the time of World::step goes, stage by stage (cf. Box2D's b2Profile). Opt-in: while
// profiling is off (World::setProfiling) no clock is read and nothing here changes.

#include <chrono>
#include <cstdint>
#include <string>

namespace rubble::sim {

/// Wall time per stage, summed since profiling was turned on.
struct StepProfile {
  std::int64_t steps = 0;           ///< World::step calls that integrated a step
  std::int64_t neighborBuilds = 0;  ///< neighbour-list rebuilds (soft; Box2D: 0)
  double neighborSeconds = 0.0;     ///< finding pairs: soft list rebuilds, Box2D collide [s]
  double contactSeconds = 0.0;      ///< contact forces: soft pair kernel, Box2D's solver [s]
  double integrateSeconds = 0.0;    ///< O(n) sweeps: soft Verlet kicks and drift, Box2D's
                                    ///< copies in and out of its bodies [s]
  double stepSeconds = 0.0;         ///< all of World::step (the rest is the World's own:
                                    ///< field schedule, health checks, rest detection) [s]
  double observeSeconds = 0.0;      ///< filled by the caller (World::addObserveTime): series
                                    ///< rows, frames, checkpoints between steps [s]
  double partBusySeconds = 0.0;     ///< soft with several parts: per step, the busiest part's
                                    ///< own time in stages (1), (3), (4), summed; the stages'
                                    ///< wall time less this is waiting and handing over [s]

  /// The World's own share: stepSeconds minus the backend stages [s].
  double worldSeconds() const {
    return stepSeconds - neighborSeconds - contactSeconds - integrateSeconds;
  }
  /// A table: per stage µs per step and share of step + observation, one line each.
  std::string table() const;
};

/// Adds the wall time of its scope to one StepProfile field, or does nothing if given nullptr.
class StageTimer {
 public:
  explicit StageTimer(double* seconds) : seconds_(seconds) {
    if (seconds_) start_ = std::chrono::steady_clock::now();
  }
  ~StageTimer() {
    if (seconds_)
      *seconds_ += std::chrono::duration<double>(std::chrono::steady_clock::now() - start_).count();
  }
  StageTimer(const StageTimer&) = delete;
  StageTimer& operator=(const StageTimer&) = delete;

 private:
  double* seconds_;
  std::chrono::steady_clock::time_point start_{};
};

}  // namespace rubble::sim
