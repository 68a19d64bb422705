// A grain resting on another (pressed by the central field) and pushed tangentially by an initial
// velocity: below the Coulomb limit the Cundall spring holds it (elastic oscillation, never
// sliding); above it the contact slides and the grain decelerates at μ f_n / m.

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

#include "../../test_worlds.h"

namespace rubble::sim {
namespace {

struct PushSetup {
  double mu = 0.5;
  double fn = 0.0;      // normal load [N]
  double m = 0.25;      // mass of the pushed grain [kg]
  double kt = 2e4 / 7;  // tangential stiffness [N/m]
  std::unique_ptr<World> world;
};

// Grain 1 (R = 1, effectively immovable: m* = 1e12) sits at O, where the field vanishes; grain 0
// (R = 0.5) rests on top of it at its equilibrium overlap; both rotations frozen.
PushSetup makeSetup(double pushSpeed) {
  PushSetup su;
  SceneDef scene;
  scene.field.g = 10.0;
  scene.field.rAst = 10.0;  // field coefficient g/R_ast = 1 /s²
  scene.quake.duration = 0.0;
  scene.contact.mu = su.mu;
  GrainModel m;
  m.add(0.5, false, 1.0, INFINITY);
  m.add(1.0, true, 1e12, INFINITY);
  su.fn = m.mass[0] * 1.0 * 1.5;  // m g r / R_ast at r ≈ 1.5
  const double deltaEq = su.fn / scene.contact.kn;
  GrainState s;
  s.resize(2);
  s.y = {1.5 - deltaEq, 0.0};
  s.vx = {pushSpeed, 0.0};
  su.world = testing::makeWorld(scene, m, s);
  return su;
}

double stickLimitSpeed(const PushSetup& su) {
  // Elastic tangential oscillation ξ = (v/ω_t) sin ω_t t, ω_t = √(k_t/m), stays within the cap
  // μ f_n / k_t while v < μ f_n / √(k_t m).
  return su.mu * su.fn / std::sqrt(su.kt * su.m);
}

TEST(Coulomb, SticksBelowTheLimit) {
  PushSetup probe = makeSetup(0.0);
  const double v = 0.6 * stickLimitSpeed(probe);
  PushSetup su = makeSetup(v);
  double maxX = 0.0;
  for (int k = 0; k < 4000; ++k) {
    su.world->step();
    maxX = std::max(maxX, std::abs(su.world->state().x[0]));
  }
  EXPECT_EQ(su.world->backend().totals().slidingSteps, 0);
  const double amplitude = v / std::sqrt(su.kt / su.m);
  EXPECT_NEAR(maxX, amplitude, 0.02 * amplitude);  // held by the spring, not carried away
}

TEST(Coulomb, SlidesAboveTheLimitWithKineticFrictionDeceleration) {
  PushSetup probe = makeSetup(0.0);
  const double v = 5.0 * stickLimitSpeed(probe);
  PushSetup su = makeSetup(v);
  // Decelerating phase: measure dv/dt over 20 ms well inside the slide (stop after ~47 ms).
  for (int k = 0; k < 20; ++k) su.world->step();
  const double v1 = su.world->state().vx[0], t1 = su.world->time();
  for (int k = 0; k < 40; ++k) su.world->step();
  const double v2 = su.world->state().vx[0], t2 = su.world->time();
  EXPECT_GT(su.world->backend().totals().slidingSteps, 50);
  const double decel = (v1 - v2) / (t2 - t1);
  const double expected = su.mu * su.fn / su.m;
  EXPECT_NEAR(decel, expected, 0.02 * expected);
  // It travels far beyond the elastic limit μ f_n / k_t.
  EXPECT_GT(su.world->state().x[0], 10.0 * su.mu * su.fn / su.kt);
}

TEST(Coulomb, FrictionlessContactHasNoTangentialForce) {
  PushSetup su = makeSetup(0.01);
  SceneDef scene = su.world->scene();
  scene.contact.mu = 0.0;
  auto w = testing::makeWorld(scene, su.world->model(), su.world->state());
  for (int k = 0; k < 200; ++k) w->step();
  EXPECT_NEAR(w->state().vx[0], 0.01, 1e-6);  // nothing resists sliding (μ = 0.5 would stop it)
}

}  // namespace
}  // namespace rubble::sim
