#pragma once
// What a run records into its trajectory (sim/io/trajectory.h): one frame at every period end
// (row 0 included) and, when asked, one every `everySeconds` through chosen quakes for slow-motion
// movies (record only the frames the outputs need: docs/RENDERING.md). Stored in the trajectory
// header as one line of text, so a resumed run records as the original did.

#include <cstdint>
#include <string>
#include <vector>

#include "sim/result.h"

namespace rubble::sim {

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
  static Result<FramePlan> parse(const std::string& text);
  bool operator==(const FramePlan&) const = default;
};

/// Parses "10,11,20-25" into a sorted list of quake indices; errors name `option` and the text.
Result<std::vector<std::int64_t>> parseQuakeList(const std::string& text,
                                                 const std::string& option);
/// Parses a duration "0.05s" or "0.05" [s], positive; errors name `option` and the text.
Result<double> parseSeconds(const std::string& text, const std::string& option);

}  // namespace rubble::sim
