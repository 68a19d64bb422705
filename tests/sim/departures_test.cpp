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

// Local torque damping (FLYWHEELS.md eq. D2) acts on torques, not on spins: a grain that touches
// nothing keeps its spin to the bit (a spin drag would brake it).
TEST(Departures, TorqueDampingLeavesALoneSpinAlone) {
  SceneDef scene = emptyField();
  scene.departure.torqueDamping = 0.7;
  auto w = testing::made(scenes::loneGrain(scene, 3.0, 2.0));
  for (int k = 0; k < 4000; ++k) ASSERT_NE(w->step(), StepOutcome::Failed);
  EXPECT_EQ(w->state().omega[0], 2.0);
}

// A fast-spinning grain hits a still one head-on: the contact slides from its first step to its
// last (slip ω0 R0 = 10 m/s against an approach of 0.5 m/s), so the friction force is μ f_n
// whatever the spins, the translation is the same with and without damping, and the torque on
// grain 0 always opposes its spin: with eq. D2 the spin it loses is (1 + α) times as large.
TEST(Departures, TorqueDampingBrakesASpinThatItsTorqueOpposes1PlusAlphaTimesHarder) {
  struct Outcome {
    double vx0, vy0, vx1, vy1, omega0, omega1;
  };
  auto collide = [](double alpha) {
    SceneDef scene = emptyField();
    scene.field.rAst = 1.0;
    scene.quake.duration = 0.0;
    scene.contact.mu = 0.5;
    scene.departure.torqueDamping = alpha;
    GrainModel m;
    m.add(0.5, false, 1.0, 1.0);
    m.add(0.5, false, 1.0, 1.0);
    GrainState st;
    st.resize(2);
    st.x = {-0.51, 0.5};
    st.vx = {0.5, 0.0};
    st.omega = {20.0, 0.0};
    auto w = testing::made(World::create(scene, std::move(m), std::move(st)));
    for (int k = 0; k < 400; ++k) EXPECT_NE(w->step(), StepOutcome::Failed);  // 0.2 s: hit, part
    const GrainState& s = w->state();
    EXPECT_GT(s.x[1] - s.x[0], 1.0) << "the grains must have parted";
    return Outcome{s.vx[0], s.vy[0], s.vx[1], s.vy[1], s.omega[0], s.omega[1]};
  };
  const Outcome paper = collide(0.0), damped = collide(0.7);
  ASSERT_LT(paper.omega0, 20.0 - 0.5);  // the collision did brake it (by 0.67 rad/s)
  EXPECT_EQ(damped.vx0, paper.vx0);
  EXPECT_EQ(damped.vy0, paper.vy0);
  EXPECT_EQ(damped.vx1, paper.vx1);
  EXPECT_EQ(damped.vy1, paper.vy1);
  EXPECT_NEAR((20.0 - damped.omega0) / (20.0 - paper.omega0), 1.7, 1e-9);
  // grain 1 is spun up by a torque of its spin's sign: damped to 1 − α of it, but for the first
  // closing half kick, when ω1 = 0 and nothing is damped (measured 0.352)
  EXPECT_GT(damped.omega1 / paper.omega1, 0.3);
  EXPECT_LT(damped.omega1 / paper.omega1, 0.4);
}

TEST(Departures, TorqueDampingOnABackendThatIntegratesItsOwnSpinsIsRefused) {
  SceneDef scene = emptyField();
  scene.backend = "box2d";
  scene.departure.torqueDamping = 0.5;
  auto w = scenes::loneGrain(scene, 3.0, 2.0);
  ASSERT_FALSE(w);
  EXPECT_NE(w.error().message.find("departure.torque_damping"), std::string::npos)
      << w.error().message;
}

}  // namespace
}  // namespace rubble::sim
