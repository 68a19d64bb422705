// A grain resting on another (pressed by the central field) and pushed tangentially by an initial
// velocity: below the Coulomb limit the Cundall spring holds it (elastic oscillation, never
// sliding); above it the contact slides and the grain decelerates at μ f_n / m.

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

#include "../../test_worlds.h"
#include "scenes/two_grains.h"

namespace rubble::sim {
namespace {

struct PushSetup {
  scenes::RestingPair pair;
  std::unique_ptr<World> world;
};

// Grain 1 (R = 1, effectively immovable) sits at O, where the field vanishes; grain 0 (R = 0.5)
// rests on top of it at its equilibrium overlap; both rotations frozen (scenes::restingPair).
PushSetup makeSetup(double pushSpeed) {
  PushSetup su;
  su.pair.pushSpeed = pushSpeed;
  su.world = testing::made(scenes::restingPair(SceneDef{}, su.pair));
  return su;
}

double stickLimitSpeed(const scenes::RestingPair& p) {
  // Elastic tangential oscillation ξ = (v/ω_t) sin ω_t t, ω_t = √(k_t/m), stays within the cap
  // μ f_n / k_t while v < μ f_n / √(k_t m).
  return p.mu * p.fn / std::sqrt(p.kt * p.mass);
}

TEST(Coulomb, SticksBelowTheLimit) {
  PushSetup probe = makeSetup(0.0);
  const double v = 0.6 * stickLimitSpeed(probe.pair);
  PushSetup su = makeSetup(v);
  double maxX = 0.0;
  for (int k = 0; k < 4000; ++k) {
    su.world->step();
    maxX = std::max(maxX, std::abs(su.world->state().x[0]));
  }
  EXPECT_EQ(su.world->backend().totals().slidingSteps, 0);
  const double amplitude = v / std::sqrt(su.pair.kt / su.pair.mass);
  EXPECT_NEAR(maxX, amplitude, 0.02 * amplitude);  // held by the spring, not carried away
}

TEST(Coulomb, SlidesAboveTheLimitWithKineticFrictionDeceleration) {
  PushSetup probe = makeSetup(0.0);
  const double v = 5.0 * stickLimitSpeed(probe.pair);
  PushSetup su = makeSetup(v);
  // Decelerating phase: measure dv/dt over 20 ms well inside the slide (stop after ~47 ms).
  for (int k = 0; k < 20; ++k) su.world->step();
  const double v1 = su.world->state().vx[0], t1 = su.world->time();
  for (int k = 0; k < 40; ++k) su.world->step();
  const double v2 = su.world->state().vx[0], t2 = su.world->time();
  EXPECT_GT(su.world->backend().totals().slidingSteps, 50);
  const double decel = (v1 - v2) / (t2 - t1);
  const double expected = su.pair.mu * su.pair.fn / su.pair.mass;
  EXPECT_NEAR(decel, expected, 0.02 * expected);
  // It travels far beyond the elastic limit μ f_n / k_t.
  EXPECT_GT(su.world->state().x[0], 10.0 * su.pair.mu * su.pair.fn / su.pair.kt);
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
