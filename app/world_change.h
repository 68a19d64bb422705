#pragma once
// A scene key changed on a running world: the one rule the shell's `set`, its `backend` and the
// live viewer's "set" follow. The pile, its clock and its contact history carry over
// (World::save / World::fromState) wherever the change allows it.

#include <memory>
#include <string>

#include "sim/result.h"
#include "sim/world.h"

namespace rubble::app {

/// The world with `assignment` ("key=value", as --set takes it) applied. Kept: positions,
/// velocities, forces, clock, contact history (dropped only when the backend changes). Refused:
/// keys that choose the grains or their placement (load the scene again), and keys that change
/// the steps per period (dt, quake.period, box2d.dt, backend) except at a period's start or end.
sim::Result<std::unique_ptr<sim::World>> changedWorld(const sim::World& world,
                                                      const std::string& assignment);

/// What can be told of `assignment` before a world is at hand: a known key, a valid value, and
/// not one that chooses the grains or their placement (the same refusal as changedWorld's).
sim::Status checkChange(const sim::SceneDef& scene, const std::string& assignment);

}  // namespace rubble::app
