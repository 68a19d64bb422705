#pragma once
// The state of `rubble shell`: one World, its series, and the commands that act on them. A
// parameter change (`set`) goes through World::save/fromState, so the pile, the clock and the
// contact history carry over wherever the change allows it (docs/ARCHITECTURE.md).

#include <atomic>
#include <functional>
#include <memory>
#include <string>
#include <vector>

#include "sim/analysis/series_recorder.h"
#include "sim/result.h"
#include "sim/world.h"

namespace rubble::app {

class ShellSession {
 public:
  /// A new world from a scene file (the series restarts).
  sim::Status load(const std::string& path);
  /// Changes one scene key of the running world. Kept: positions, velocities, forces, clock,
  /// contact history (dropped only when the backend changes). Refused: keys that choose the
  /// grains or their placement (load the scene again), and keys that change the steps per
  /// period (dt, quake.period, box2d.dt, backend) except at a period's start or end.
  sim::Status set(const std::string& assignment);
  /// Advances `n` quakes (to the next `n` period ends); `onRow` hears each row. Stops early,
  /// with the state intact, when `stop` becomes true.
  sim::Status runQuakes(long n, const std::atomic<bool>* stop,
                        const std::function<void(const sim::SeriesRow&)>& onRow);
  /// Advances `n` steps.
  sim::Status steps(long n, const std::atomic<bool>* stop);
  /// Writes the world now as a checkpoint file (docs/FORMATS.md), any time.
  sim::Status checkpoint(const std::string& path) const;
  /// Writes a run directory (scene.toml, series.csv, checkpoint.bin) that `rubble run --resume
  /// --out DIR` continues; only at a period end (where a run's checkpoints are), into a
  /// directory holding no run yet.
  sim::Status save(const std::string& dir) const;

  bool hasWorld() const { return world_ != nullptr; }
  const sim::World& world() const { return *world_; }
  const std::vector<sim::SeriesRow>& series() const { return series_.rows(); }

 private:
  std::unique_ptr<sim::World> world_;
  sim::SeriesRecorder series_;
};

}  // namespace rubble::app
