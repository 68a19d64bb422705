#include "sim/analysis/series_recorder.h"

#include "sim/world.h"

namespace rubble::sim {

const SeriesRow& SeriesRecorder::observe(const World& world) {
  rows_.push_back(observePeriodEnd(world, rows_.empty() ? nullptr : &previous_));
  previous_ = world.state();
  return rows_.back();
}

void SeriesRecorder::resume(std::vector<SeriesRow> rows, const GrainState& previous) {
  rows_ = std::move(rows);
  previous_ = previous;
}

void SeriesRecorder::clear() {
  rows_.clear();
  previous_ = GrainState{};
}

}  // namespace rubble::sim
