#pragma once
// Which recorded frames a picture, movie or export shows: by quake, by time, by range, and the
// same instants across side-by-side runs. The one place every picture path chooses frames.

#include <cstdint>
#include <string>
#include <vector>

#include "sim/io/trajectory.h"
#include "sim/result.h"

namespace rubble::sim {

/// The period-end frame of `quake`; else the nearest period end when `quake` lies within the
/// recorded range (with a line appended to `note`); else an error naming the range.
Result<std::size_t> periodEndFrame(const TrajectoryReader& run, std::int64_t quake,
                                   std::string& note);
/// The frame nearest to time `t` [s] (a line appended to `note` when it is more than 1 µs off).
Result<std::size_t> nearestTimeFrame(const TrajectoryReader& run, double t, std::string& note);
/// The frames of quakes `from` to `to` (period ends and slow-motion frames), every `every`-th.
std::vector<std::size_t> framesInRange(const TrajectoryReader& run, std::int64_t from,
                                       std::int64_t to, std::int64_t every);
/// For runs shown side by side: picks[r][k] is the frame of runs[r] at the instant of
/// runs[0]'s frame firstPicks[k]: the same period end, or else the same time within 10⁻⁶ T
/// (backends step differently, so their step counters never agree). `names` name the runs in
/// the error when one lacks an instant.
Result<std::vector<std::vector<std::size_t>>> matchFrames(
    const std::vector<const TrajectoryReader*>& runs, const std::vector<std::size_t>& firstPicks,
    const std::vector<std::string>& names);

}  // namespace rubble::sim
