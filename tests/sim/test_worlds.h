#pragma once
// Small hand-built worlds for physics tests.

#include <gtest/gtest.h>

#include <memory>

#include "sim/grains.h"
#include "sim/scene.h"
#include "sim/world.h"

namespace rubble::sim::testing {

/// A scene with no field and no quake: grains interact through contacts only.
inline SceneDef contactOnlyScene() {
  SceneDef s;
  s.field.g = 0.0;
  s.field.rAst = 1.0;
  s.quake.duration = 0.0;
  return s;
}

/// Builds a world from explicit grains, failing the test if it cannot.
inline std::unique_ptr<World> makeWorld(const SceneDef& scene, GrainModel model, GrainState state) {
  auto w = World::create(scene, std::move(model), std::move(state));
  EXPECT_TRUE(w) << (w ? "" : w.error().message);
  return w ? std::move(*w) : nullptr;
}

/// Builds the scene's ring-placed world, failing the test if it cannot.
inline std::unique_ptr<World> makeWorld(const SceneDef& scene) {
  auto w = World::create(scene);
  EXPECT_TRUE(w) << (w ? "" : w.error().message);
  return w ? std::move(*w) : nullptr;
}

/// A scene of n grains (20 % large) that settles quickly: for determinism and restart tests.
inline SceneDef smallPileScene(int n) {
  SceneDef s;
  s.grains.nLarge = n / 5;
  s.grains.nSmall = n - n / 5;
  s.quake.period = 2.0;
  s.quake.duration = 0.2;
  s.grains.inertiaScale = 1.0;
  s.contact.mu = 0.5;
  return s;
}

}  // namespace rubble::sim::testing
