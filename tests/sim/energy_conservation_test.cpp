// With γ = 0, μ = 0 and no quake the model is conservative: kinetic + contact + field energy
// must stay constant up to velocity Verlet's bounded fluctuation (docs/PHYSICS.md).

#include <gtest/gtest.h>

#include <cmath>

#include "scenes/piles.h"
#include "sim/observables.h"
#include "sim/random.h"
#include "test_worlds.h"

namespace rubble::sim {
namespace {

TEST(EnergyConservation, DensePileWithoutDissipationOver1e5Steps) {
  // Settle the paper's 1000 grains, frictionless but damped, for one period: a dense pile.
  SceneDef scene;
  scene.grains.inertiaScale = 1.0;
  scene.quake.duration = 0.0;
  scene.contact.mu = 0.0;
  auto settle = testing::made(scenes::settledPile(scene));
  ASSERT_TRUE(settle);
  // Then switch dissipation off and stir it: random velocities of ~0.1 m/s keep contacts busy.
  SceneDef conservative = scene;
  conservative.contact.gamma = 0.0;
  conservative.contact.mu = 0.0;
  GrainState s = settle->state();
  Rng rng(11);
  for (std::size_t i = 0; i < s.size(); ++i) {
    s.vx[i] += rng.uniform(-0.1, 0.1);
    s.vy[i] += rng.uniform(-0.1, 0.1);
    s.omega[i] += rng.uniform(-0.1, 0.1);
  }
  auto w = testing::makeWorld(conservative, settle->model(), s);
  const Energies e0 = w->energies();
  double worst = 0.0, moving = 0.0;
  std::int64_t contactSteps = 0;
  for (int k = 1; k <= 100000; ++k) {
    ASSERT_NE(w->step(), StepOutcome::Failed) << w->failure();
    if (k % 500 == 0) {
      const Energies e = w->energies();
      worst = std::max(worst, std::abs(e.total() - e0.total()));
      moving = std::max(moving, e.kinetic() + e.contact);
      contactSteps += w->backend().totals().contacts;
    }
  }
  const double drift = std::abs(w->energies().total() - e0.total());
  // A dense pile; at e = 1 it rattles, so about one contact per grain at any instant.
  EXPECT_GT(contactSteps / 200, 400);
  EXPECT_LT(drift / std::abs(e0.total()), 1e-4);
  EXPECT_LT(worst / std::abs(e0.total()), 1e-4);
  // Stricter: against the energy that actually moves (kinetic + contact), not the field's.
  EXPECT_LT(worst, 1e-2 * moving) << "moving " << moving << " worst " << worst;
}

}  // namespace
}  // namespace rubble::sim
