#pragma once
// The recorder the run loop calls to write a run's trajectory (sim/io/trajectory.h) as its
// FramePlan asks (sim/io/frame_plan.h): one frame at every period end, plus slow-motion frames.

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "sim/io/frame_plan.h"
#include "sim/io/trajectory.h"
#include "sim/result.h"

namespace rubble::sim {

class World;

/// Writes the plan's frames while a run steps. Called at three points of the run loop: open()
/// once the world exists, afterStep() after every good step, sync() before every checkpoint.
class FrameRecorder {
 public:
  FrameRecorder(FramePlan plan, std::string path);
  /// New run: creates the file (or removes a stale one when recording is off). Resume: reopens
  /// the file, cuts it back to the world's clock (the checkpoint's) and continues with the plan
  /// stored in it; without a file there is nothing to continue and nothing is recorded.
  Status open(const World& world, bool resume);
  /// Records the frames the plan asks for at the world's current clock.
  Status afterStep(const World& world, bool periodEnd);
  /// Flushes written frames to disk.
  Status sync();
  /// One line for the run log describing what is recorded.
  const std::string& note() const { return note_; }
  /// After a resume: which period-end frames the file lacks for good, "" when none.
  const std::string& warning() const { return warning_; }
  /// The plan in force (the stored one after a resume).
  const FramePlan& plan() const { return plan_; }

 private:
  bool slowMotion(std::int64_t quake) const;
  Status restoreCheckpointFrame(const World& world);
  FramePlan plan_;
  std::string path_;
  std::optional<TrajectoryWriter> writer_;
  std::int64_t stride_ = 0;  // steps between slow-motion frames; 0 = none
  std::string note_;
  std::string warning_;
  bool restored_ = false;  // resume wrote the checkpoint's frame again
};

}  // namespace rubble::sim
