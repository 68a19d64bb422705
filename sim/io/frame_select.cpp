#include "sim/io/frame_select.h"

#include <cmath>
#include <cstdlib>

namespace rubble::sim {

Result<std::size_t> periodEndFrame(const TrajectoryReader& tr, std::int64_t quake,
                                   std::string& note) {
  std::int64_t best = -1, first = -1, last = -1;
  const auto& frames = tr.frames();
  for (std::size_t i = 0; i < frames.size(); ++i) {
    if (!frames[i].periodEnd) continue;
    const std::int64_t q = frames[i].quake;
    if (first < 0) first = q;
    last = q;
    if (best < 0 ||
        std::llabs(q - quake) < std::llabs(frames[static_cast<std::size_t>(best)].quake - quake))
      best = static_cast<std::int64_t>(i);
  }
  if (best < 0) return Error{"trajectory '" + tr.path() + "' holds no period-end frame"};
  if (quake < first || quake > last)
    return Error{"quake " + std::to_string(quake) + " is not in '" + tr.path() +
                 "': it holds quakes " + std::to_string(first) + " to " + std::to_string(last) +
                 " (run more quakes with rubble run --resume)"};
  const std::int64_t got = frames[static_cast<std::size_t>(best)].quake;
  if (got != quake)
    note += "quake " + std::to_string(quake) + " was not recorded; using quake " +
            std::to_string(got) + ", the nearest\n";
  return static_cast<std::size_t>(best);
}

Result<std::size_t> nearestTimeFrame(const TrajectoryReader& tr, double t, std::string& note) {
  const auto& frames = tr.frames();
  if (frames.empty()) return Error{"trajectory '" + tr.path() + "' holds no frame"};
  std::size_t best = 0;
  for (std::size_t i = 1; i < frames.size(); ++i)
    if (std::abs(frames[i].time - t) < std::abs(frames[best].time - t)) best = i;
  if (std::abs(frames[best].time - t) > 1e-6)
    note += "t = " + std::to_string(t) +
            " s: using the nearest frame, t = " + std::to_string(frames[best].time) + " s\n";
  return best;
}

std::vector<std::size_t> framesInRange(const TrajectoryReader& tr, std::int64_t from,
                                       std::int64_t to, std::int64_t every) {
  std::vector<std::size_t> picks;
  const auto& frames = tr.frames();
  const std::int64_t stride = every < 1 ? 1 : every;
  for (std::size_t i = 0, k = 0; i < frames.size(); ++i)
    if (frames[i].quake >= from && frames[i].quake <= to && k++ % stride == 0) picks.push_back(i);
  return picks;
}

Result<std::vector<std::vector<std::size_t>>> matchFrames(
    const std::vector<const TrajectoryReader*>& runs, const std::vector<std::size_t>& firstPicks,
    const std::vector<std::string>& names) {
  std::vector<std::vector<std::size_t>> picks(runs.size());
  if (runs.empty()) return picks;
  picks[0] = firstPicks;
  const auto& frames = runs[0]->frames();
  const double tolerance = 1e-6 * runs[0]->header().pile.quakePeriod;
  for (std::size_t r = 1; r < runs.size(); ++r) {
    const auto& other = runs[r]->frames();
    for (std::size_t i : firstPicks) {
      const FrameInfo& f = frames[i];
      std::int64_t match = -1;
      for (std::size_t j = 0; j < other.size() && match < 0; ++j)
        if (f.periodEnd ? other[j].periodEnd && other[j].quake == f.quake
                        : !other[j].periodEnd && std::abs(other[j].time - f.time) <= tolerance)
          match = static_cast<std::int64_t>(j);
      if (match < 0)
        return Error{"'" + names[r] + "' has no frame at t = " + std::to_string(f.time) +
                     " s (quake " + std::to_string(f.quake) + "), which '" + names[0] +
                     "' has: side-by-side runs need the same recorded instants"};
      picks[r].push_back(static_cast<std::size_t>(match));
    }
  }
  return picks;
}

}  // namespace rubble::sim
