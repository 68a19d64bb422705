// Two-grain head-on collisions in the soft backend against the exact solution of the linear
// contact equation (sim/contact_restitution.h), for both contact-end rules.
//
// The integrator is second order in dt (contact onset sampled impulse-exactly, dashpot from the
// predicted velocity). At the paper's dt = 5e-4 s its error in e is ~2 % for the smallest pair
// (ω dt = 0.18 and γ dt / m_eff = 0.19 per step) and < 0.2 % for R = 1 grains; the 0.5 % check
// runs at dt = 1e-4 s, and the paper-dt errors are bounded separately (docs/PHYSICS.md has the
// table; bench/speed_vs_error measures it against cost).

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <tuple>

#include "../../test_worlds.h"
#include "sim/contact_restitution.h"

namespace rubble::sim {
namespace {

// Grain 0 at x < 0 moving right at 0.5 m/s, grain 1 at rest (scenes::measureRestitution: the
// relative speed after they part, and the force duration with contact start and force end
// located by linear interpolation between steps).
scenes::Rebound collide(double r0, double r1, bool attractive, double dt) {
  SceneDef scene;
  scene.contact.attractiveDashpot = attractive;
  scene.dt = dt;
  return testing::rebound(scene, {.ri = r0, .rj = r1});
}

class Restitution : public ::testing::TestWithParam<std::tuple<double, double, bool>> {};

TEST_P(Restitution, MatchesExactLinearContact) {
  const auto [r0, r1, attractive] = GetParam();
  const double mEff = effectiveMass(r0 * r0, r1 * r1);
  const LinearContactSolution exact = linearContact(1e4, 30.0, mEff, attractive);
  const scenes::Rebound got = collide(r0, r1, attractive, 1e-4);
  EXPECT_NEAR(got.restitution, exact.restitution, 0.005 * exact.restitution)
      << "e exact " << exact.restitution;
  EXPECT_NEAR(got.forceDuration, exact.forceDuration, 0.02 * exact.forceDuration)
      << "t_c exact " << exact.forceDuration;
}

TEST_P(Restitution, PaperDtErrorIsBounded) {
  const auto [r0, r1, attractive] = GetParam();
  const double mEff = effectiveMass(r0 * r0, r1 * r1);
  const LinearContactSolution exact = linearContact(1e4, 30.0, mEff, attractive);
  const scenes::Rebound got = collide(r0, r1, attractive, 5e-4);
  const double bound = std::min(r0, r1) >= 1.0 ? 0.005 : 0.05;
  EXPECT_NEAR(got.restitution, exact.restitution, bound * exact.restitution);
  EXPECT_NEAR(got.forceDuration, exact.forceDuration, 0.05 * exact.forceDuration);
}

INSTANTIATE_TEST_SUITE_P(
    SizePairs, Restitution,
    ::testing::Values(std::make_tuple(0.4, 0.4, false), std::make_tuple(0.5, 0.5, false),
                      std::make_tuple(0.5, 1.0, false), std::make_tuple(1.0, 1.0, false),
                      std::make_tuple(1.2, 1.2, false), std::make_tuple(0.4, 0.4, true),
                      std::make_tuple(0.5, 0.5, true), std::make_tuple(0.5, 1.0, true),
                      std::make_tuple(1.2, 1.2, true)));

// With the dashpot allowed to pull, f_n < 0 near the end of the contact. A head-on impact has
// no tangential slip, so no tangential force and no spin: the Coulomb cap is μ max(f_n, 0) = 0
// there. (A signed cap, μ f_n, forced |F_t| = μ |f_n| and spun both grains.)
TEST(Restitution, AHeadOnImpactWithAPullingDashpotSpinsNothing) {
  SceneDef scene;
  scene.contact.attractiveDashpot = true;
  auto w = testing::made(scenes::headOnPair(scene, {.ri = 0.5, .rj = 0.5}));
  bool pulled = false;
  for (int k = 0; k < 4000; ++k) {
    ASSERT_NE(w->step(), StepOutcome::Failed) << w->failure();
    const double delta = 1.0 - (w->state().x[1] - w->state().x[0]);
    const double vn = w->state().vx[0] - w->state().vx[1];
    pulled = pulled || (delta > 0 && 1e4 * delta + 30.0 * vn < 0);
  }
  EXPECT_TRUE(pulled) << "the contact must reach its pulling phase";
  EXPECT_EQ(w->state().omega[0], 0.0);
  EXPECT_EQ(w->state().omega[1], 0.0);
  EXPECT_EQ(w->state().vy[0], 0.0);
}

TEST(Restitution, ConvergesAtSecondOrderInDt) {
  const double exact = linearContact(1e4, 30.0, effectiveMass(0.25, 0.25), false).restitution;
  const double e1 = std::abs(collide(0.5, 0.5, false, 5e-4).restitution - exact);
  const double e2 = std::abs(collide(0.5, 0.5, false, 2.5e-4).restitution - exact);
  EXPECT_LT(e2, e1 / 3.0) << e1 << " " << e2;  // first order would only halve it
}

}  // namespace
}  // namespace rubble::sim
