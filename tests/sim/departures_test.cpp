// Departures from the paper's model (sim/scene.h DepartureDef, docs/FLYWHEELS.md "Departures"):
// each does what it states, and nothing when off.

#include <gtest/gtest.h>

#include <cmath>

#include "scenes/two_grains.h"
#include "test_worlds.h"

namespace rubble::sim {
namespace {

SceneDef emptyField() {
  SceneDef scene;
  scene.field.g = 0.0;  // no field: the grain stays where it is, only its spin changes
  scene.field.rAst = 20.0;
  return scene;
}

// dω/dt = -c ω (FLYWHEELS.md eq. D1) for a grain that touches nothing: ω(t) = ω0 e^{-c t}.
TEST(Departures, SpinDragDecaysALoneSpinExponentially) {
  SceneDef scene = emptyField();
  scene.departure.spinDrag = 0.5;
  auto w = testing::made(scenes::loneGrain(scene, 3.0, 2.0));
  const int steps = 4000;  // 2 s at dt = 5e-4 s
  double previous = w->state().omega[0];
  for (int k = 0; k < steps; ++k) {
    ASSERT_NE(w->step(), StepOutcome::Failed);
    ASSERT_LT(w->state().omega[0], previous);
    previous = w->state().omega[0];
  }
  const double t = steps * w->dt();
  EXPECT_NEAR(w->state().omega[0], 2.0 * std::exp(-0.5 * t), 1e-12);
}

TEST(Departures, WithoutSpinDragALoneSpinKeepsItsBits) {
  SceneDef scene = emptyField();
  ASSERT_EQ(scene.departure.spinDrag, 0.0);  // the paper's law is the default
  auto w = testing::made(scenes::loneGrain(scene, 3.0, 2.0));
  for (int k = 0; k < 4000; ++k) ASSERT_NE(w->step(), StepOutcome::Failed);
  EXPECT_EQ(w->state().omega[0], 2.0);
}

TEST(Departures, SpinDragOnABackendThatKeepsItsOwnSpinsIsRefused) {
  SceneDef scene = emptyField();
  scene.backend = "box2d";
  scene.departure.spinDrag = 1.0;
  auto w = scenes::loneGrain(scene, 3.0, 2.0);
  ASSERT_FALSE(w);
  EXPECT_NE(w.error().message.find("departure.spin_drag"), std::string::npos) << w.error().message;
}

}  // namespace
}  // namespace rubble::sim
