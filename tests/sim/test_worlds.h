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

/// Two grains on the x axis with no field and no quake: grain 0 (radius ri) at x < 0 moving
/// right at v0 towards grain 1 (radius rj) at rest, a clearance `gap` apart. Both rotations are
/// free (J* = 1): a head-on collision does not spin them.
inline std::unique_ptr<World> headOnPair(const SceneDef& base, double ri, double rj, double gap,
                                         double v0 = 0.5) {
  SceneDef s = base;
  s.field.g = 0.0;
  s.field.rAst = 1.0;
  s.quake.duration = 0.0;
  GrainModel m;
  m.add(ri, ri > 0.7, 1.0, 1.0);
  m.add(rj, rj > 0.7, 1.0, 1.0);
  GrainState st;
  st.resize(2);
  st.x = {-ri - gap, rj};
  st.vx = {v0, 0.0};
  return makeWorld(s, m, st);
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
