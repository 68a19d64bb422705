#pragma once
// Everything that changes as a World steps, as one value (MuJoCo's mjData; Box2D's body.h keeps a
// like split): the clock, the grains' mutable arrays, the backend's contact history and the
// period's contact counters. World::save() returns it and World::restore() takes it back, so
// save → restore → step gives the same bits as stepping on (checkpoints, the shell's `set`,
// resume all go through it). The constant data (GrainModel, SceneDef) is not part of it.

#include <cstdint>
#include <vector>

#include "sim/backend.h"
#include "sim/grains.h"

namespace rubble::sim {

/// The World's clock.
struct WorldClock {
  std::int64_t period = 0;        ///< period index: 0 is the initial collapse
  std::int64_t stepInPeriod = 0;  ///< steps into the period (stepsPerPeriod at its end)
  std::int64_t stepsTaken = 0;    ///< steps integrated since the start
  std::int64_t integratedInPeriod =
      0;                     ///< steps integrated in this period (fewer after a rest skip)
  bool skippedRest = false;  ///< rest detection ended this period early
  bool operator==(const WorldClock&) const = default;
};

/// The mutable state of a World.
struct WorldState {
  WorldClock clock;
  GrainState grains;                          ///< positions, velocities, angles and the forces
                                              ///< at the current positions
  std::vector<ContactHistoryEntry> contacts;  ///< the backend's contact history, (i, j) order
  ContactTotals counters;                     ///< contact counters since the period began
};

}  // namespace rubble::sim
