#pragma once
// GoogleTest helpers around the shared scenes (tests/scenes): build a world, or measure, or fail
// the test.

#include <gtest/gtest.h>

#include <memory>

#include "scenes/two_grains.h"
#include "sim/grains.h"
#include "sim/result.h"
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

/// The world of a shared scene (scenes::smallPile(...), ...), failing the test if it is an error.
inline std::unique_ptr<World> made(Result<std::unique_ptr<World>> w) {
  EXPECT_TRUE(w) << (w ? "" : w.error().message);
  return w ? std::move(*w) : nullptr;
}

/// Builds a world from explicit grains, failing the test if it cannot.
inline std::unique_ptr<World> makeWorld(const SceneDef& scene, GrainModel model, GrainState state) {
  return made(World::create(scene, std::move(model), std::move(state)));
}

/// Builds the scene's ring-placed world, failing the test if it cannot.
inline std::unique_ptr<World> makeWorld(const SceneDef& scene) {
  return made(World::create(scene));
}

/// scenes::measureRestitution, failing the test if a step failed or the grains never touched.
inline scenes::Rebound rebound(const SceneDef& base, const scenes::HeadOn& h) {
  const scenes::Rebound got = scenes::measureRestitution(base, h);
  EXPECT_EQ(got.failure, "");
  EXPECT_TRUE(got.touched);
  return got;
}

}  // namespace rubble::sim::testing
