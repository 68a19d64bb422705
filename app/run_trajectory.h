#pragma once
// Opening a run's recorded frames (used by snap, movie and export).

#include <string>

#include "sim/result.h"
#include "sim/io/trajectory.h"

namespace rubble::app {

/// Opens RUN: a run directory (its trajectory.bin) or a trajectory file. Errors say why there
/// are no frames (recording off, not a run) and what to do.
sim::Result<sim::TrajectoryReader> openTrajectory(const std::string& run);

}  // namespace rubble::app
