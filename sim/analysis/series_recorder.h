#pragma once
// The per-quake series as a World produces it: one row at each period end, displacements measured
// from the previous period end. The one recorder the run loop and the shell share.

#include <vector>

#include "sim/analysis/series.h"
#include "sim/grains.h"

namespace rubble::sim {

class World;

class SeriesRecorder {
 public:
  /// Observes `world` at a period end and appends the row.
  const SeriesRow& observe(const World& world);
  /// Continues a series read back (resume): the next row's displacements start from `previous`,
  /// the positions at the last row's period end.
  void resume(std::vector<SeriesRow> rows, const GrainState& previous);
  /// Forgets every row (a new world).
  void clear();
  const std::vector<SeriesRow>& rows() const { return rows_; }
  bool empty() const { return rows_.empty(); }

 private:
  std::vector<SeriesRow> rows_;
  GrainState previous_;  // positions at the last period end; empty before the first row
};

}  // namespace rubble::sim
