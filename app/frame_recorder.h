#pragma once
// Which frames a run records into its trajectory (trajectory.bin, sim/trajectory.h), and the
// recorder the run loop calls: one frame at every period end (row 0 included), plus, when asked,
// one every `everySeconds` through chosen quakes for slow-motion movies (DESIGN.md §5: record
// only the frames the outputs need).

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "sim/result.h"
#include "sim/io/trajectory.h"

namespace rubble::sim {
class World;
}

namespace rubble::app {

/// What to record.
struct FramePlan {
  bool enabled = true;               ///< write trajectory.bin at all (--no-frames: false)
  double everySeconds = 0.0;         ///< extra frames this often during `quakes` [s]; e.g. 0.05
  std::vector<std::int64_t> quakes;  ///< quakes recorded in slow motion: quake N's period runs
                                     ///< from N T to (N + 1) T, shaking then settling
  bool contacts = false;             ///< store contact lists (i, j, f_n) for force chains

  /// One line, e.g. "every=0.05 quakes=10,11 contacts=0", kept in the trajectory header.
  std::string format() const;
  /// Reads format()'s line back; errors name the text.
  static sim::Result<FramePlan> parse(const std::string& text);
};

/// Parses "10,11,20-25" into a sorted list of quake indices; errors name `option` and the text.
sim::Result<std::vector<std::int64_t>> parseQuakeList(const std::string& text,
                                                      const std::string& option);
/// Parses a duration "0.05s" or "0.05" [s], positive; errors name `option` and the text.
sim::Result<double> parseSeconds(const std::string& text, const std::string& option);

/// Writes the plan's frames while a run steps. Called at three points of the run loop: open()
/// once the world exists, afterStep() after every good step, sync() before every checkpoint.
class FrameRecorder {
 public:
  FrameRecorder(FramePlan plan, std::string path);
  /// New run: creates the file (or removes a stale one when recording is off). Resume: reopens
  /// the file, cuts it back to the world's clock (the checkpoint's) and continues with the plan
  /// stored in it; without a file there is nothing to continue and nothing is recorded.
  sim::Status open(const sim::World& world, bool resume);
  /// Records the frames the plan asks for at the world's current clock.
  sim::Status afterStep(const sim::World& world, bool periodEnd);
  /// Flushes written frames to disk.
  sim::Status sync();
  /// One line for the run log describing what is recorded.
  const std::string& note() const { return note_; }
  /// The plan in force (the stored one after a resume).
  const FramePlan& plan() const { return plan_; }

 private:
  bool slowMotion(std::int64_t quake) const;
  FramePlan plan_;
  std::string path_;
  std::optional<sim::TrajectoryWriter> writer_;
  std::int64_t stride_ = 0;  // steps between slow-motion frames; 0 = none
  std::string note_;
};

}  // namespace rubble::app
