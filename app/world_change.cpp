#include "app/world_change.h"

#include <algorithm>

#include "sim/io/scene_io.h"
#include "sim/placement.h"

namespace rubble::app {
namespace {

// Keys fixed once the grains exist: their counts, radii and placement.
bool grainsDiffer(const sim::SceneDef& a, const sim::SceneDef& b) {
  const sim::GrainsDef &x = a.grains, &y = b.grains;
  return x.nLarge != y.nLarge || x.nSmall != y.nSmall || x.largeMin != y.largeMin ||
         x.largeMax != y.largeMax || x.smallMin != y.smallMin || x.smallMax != y.smallMax ||
         a.init.seed != b.init.seed || a.init.gap != b.init.gap ||
         a.init.relaxOverlap != b.init.relaxOverlap;
}

// The same grains with the new scene's mass and inertia scales (m*, J*).
sim::GrainModel rescaled(const sim::GrainModel& m, const sim::SceneDef& scene) {
  sim::GrainModel out;
  for (std::size_t i = 0; i < m.size(); ++i)
    sim::addGrain(out, scene, m.radius[i], m.large[i] != 0);
  return out;
}

}  // namespace

sim::Status checkChange(const sim::SceneDef& before, const std::string& assignment) {
  sim::SceneDef scene = before;
  if (sim::Status s = sim::applyOverride(scene, assignment); !s) return s;
  if (grainsDiffer(before, scene))
    return sim::Error{"'" + assignment +
                      "' changes the grains or their placement, which this pile has already "
                      "chosen: load the scene again with the change"};
  return sim::okStatus();
}

sim::Result<std::unique_ptr<sim::World>> changedWorld(const sim::World& world,
                                                      const std::string& assignment) {
  const sim::SceneDef& before = world.scene();
  if (sim::Status s = checkChange(before, assignment); !s) return s.error();
  sim::SceneDef scene = before;
  (void)sim::applyOverride(scene, assignment);  // checked just above
  sim::WorldState state = world.save();
  if (scene.backend != before.backend) {
    state.contacts.clear();  // each backend keeps its own contact state
    state.counters = {};
  }
  const sim::GrainModel model = rescaled(world.model(), scene);
  auto probe = sim::World::create(scene, model, state.grains);  // its steps per period
  if (!probe) return probe.error();
  const std::int64_t oldSteps = world.stepsPerPeriod(), newSteps = (*probe)->stepsPerPeriod();
  if (newSteps != oldSteps) {
    if (state.clock.stepInPeriod == oldSteps)
      state.clock.stepInPeriod = newSteps;
    else if (state.clock.stepInPeriod != 0)
      return sim::Error{"'" + assignment + "' changes the steps per period (" +
                        std::to_string(oldSteps) + " -> " + std::to_string(newSteps) +
                        "): change it at a period end (run 1 first)"};
    state.clock.integratedInPeriod = std::min(state.clock.integratedInPeriod, newSteps);
  }
  return sim::World::fromState(scene, model, state);
}

}  // namespace rubble::app
