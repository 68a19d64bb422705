// The soft backend's pair loop on one pair, against forces, torques and bookkeeping worked out by
// hand: two R = 0.5 grains on the x axis (n = +x, t̂ = +y), k_n = 1e4 N/m, γ = 30 kg/s,
// k_t = 2000 N/m, μ = 0.5.

#include "sim/backends/soft/contact_forces.h"

#include <gtest/gtest.h>

#include <cstdint>
#include <vector>

namespace rubble::sim::soft {
namespace {

struct OnePair {
  ContactParams p{1e4, 30.0, 2000.0, 0.5};
  std::vector<double> x{0.0, 0.99}, y{0.0, 0.0};  // δ = 0.01 m
  std::vector<double> vx{0.0, 0.0}, vy{0.0, 0.0}, w{0.0, 0.0};
  std::vector<double> vpx{0.5, 0.0}, vpy{0.0, 0.0};  // closing at v_n = 0.5 m/s
  std::vector<double> r{0.5, 0.5}, invR{2.0, 2.0};
  std::vector<double> fx{0.0, 0.0}, fy{0.0, 0.0}, tq{0.0, 0.0};
  std::uint32_t first = 0, second = 1;
  double xi = 0.0;
  std::uint8_t touching = 1;  // an established contact unless a test says otherwise
  ContactTotals totals;

  void run(bool attractive, bool rotation, double dt) {
    const PairArrays pairs{1, &first, &second, &xi, &touching};
    const GrainArrays g{x.data(),   y.data(), vx.data(),   vy.data(), w.data(),  vpx.data(),
                        vpy.data(), r.data(), invR.data(), fx.data(), fy.data(), tq.data()};
    contactKernel(attractive, rotation, true)(p, pairs, g, dt, totals);
  }
};

constexpr double kTol = 1e-9;

TEST(ContactForces, EstablishedContactSpringDashpotAndCundallSpring) {
  OnePair c;
  c.vy = {0.2, 0.0};  // grain i slides up past j at 0.2 m/s
  c.w = {1.0, 0.0};   // and spins counter-clockwise: its contact point moves at +ω R = +0.5
  c.run(false, true, 1e-3);
  // f_n = 1e4 · 0.01 + 30 · 0.5 = 115 N; v_t = 0.2 + 1 · 0.5 = 0.7 m/s, ξ = 0.7 · 1e-3 m,
  // F_t = -2000 ξ = -1.4 N (|F_t| < μ f_n = 57.5 N: sticks). On i: -f_n n + F_t t̂.
  EXPECT_NEAR(c.fx[0], -115.0, kTol);
  EXPECT_NEAR(c.fy[0], -1.4, kTol);
  EXPECT_NEAR(c.fx[1], 115.0, kTol);
  EXPECT_NEAR(c.fy[1], 1.4, kTol);
  // Torques R F_t on both: friction on i acts at +R x̂ downwards, on j at -R x̂ upwards; both
  // r × F = -0.7 N m, opposing i's spin and the slip.
  EXPECT_NEAR(c.tq[0], -0.7, kTol);
  EXPECT_NEAR(c.tq[1], -0.7, kTol);
  EXPECT_NEAR(c.xi, 7e-4, 1e-15);
  EXPECT_EQ(c.touching, 1);
  EXPECT_EQ(c.totals.contacts, 1);
  EXPECT_EQ(c.totals.contactSteps, 1);
  EXPECT_EQ(c.totals.sliding, 0);
  EXPECT_NEAR(c.totals.maxOverlapRatio, 0.02, kTol);  // δ / min(R) = 0.01 / 0.5
}

TEST(ContactForces, FrozenRotationIgnoresSpinAndGivesNoTorque) {
  OnePair c;
  c.vy = {0.2, 0.0};
  c.w = {1.0, 0.0};
  c.run(false, false, 1e-3);
  EXPECT_NEAR(c.fy[0], -0.4, kTol);  // v_t = 0.2 only: F_t = -2000 · 2e-4
  EXPECT_EQ(c.tq[0], 0.0);
  EXPECT_EQ(c.tq[1], 0.0);
}

TEST(ContactForces, SlidingContactSitsAtTheCapAndIsCounted) {
  OnePair c;
  c.vy = {100.0, 0.0};  // ξ would be 0.1 m, F_t -200 N: capped at μ f_n = 57.5 N
  c.run(false, true, 1e-3);
  EXPECT_NEAR(c.fy[0], -57.5, kTol);
  EXPECT_NEAR(c.xi, 57.5 / 2000.0, 1e-12);
  EXPECT_EQ(c.totals.sliding, 1);
  EXPECT_EQ(c.totals.slidingSteps, 1);
}

TEST(ContactForces, FreshContactWeighsTheDashpotByItsOnsetTime) {
  OnePair c;
  c.x = {0.0, 0.9999};  // δ = 1e-4 m at v_n = 0.5 m/s: began τ = 2e-4 s ago
  c.touching = 0;
  c.vy = {1.0, 0.0};
  c.run(false, true, 1e-3);
  // Dashpot weight τ/dt + 1/2 = 0.7: f_n = 1e4 · 1e-4 + 30 · 0.7 · 0.5 = 1 + 10.5 = 11.5 N.
  EXPECT_NEAR(c.fx[0], -11.5, 1e-8);
  // The slip accumulates over τ only: ξ = 1.0 · 2e-4 m.
  EXPECT_NEAR(c.xi, 2e-4, 1e-12);
  EXPECT_EQ(c.touching, 1);
}

TEST(ContactForces, AtAttachNothingSlipsAndContactsCountAsEstablished) {
  OnePair c;
  c.touching = 0;
  c.vy = {1.0, 0.0};
  c.run(false, true, 0.0);
  EXPECT_NEAR(c.fx[0], -115.0, kTol);  // full dashpot weight: no onset correction at dt = 0
  EXPECT_EQ(c.xi, 0.0);
  EXPECT_EQ(c.fy[0], 0.0);
  EXPECT_EQ(c.touching, 1);
}

TEST(ContactForces, PartedPairLosesItsHistory) {
  OnePair c;
  c.x = {0.0, 1.0001};  // apart by 1e-4 m
  c.vpx = {-0.5, 0.0};  // separating at 0.5 m/s
  c.xi = 3e-3;
  c.run(false, true, 1e-3);
  EXPECT_EQ(c.fx[0], 0.0);  // the default law never pulls
  EXPECT_EQ(c.xi, 0.0);
  EXPECT_EQ(c.touching, 0);
  EXPECT_EQ(c.totals.contacts, 0);
}

TEST(ContactForces, AttractiveLawAddsTheRestOfThePullWhenAPairParts) {
  OnePair c;
  c.x = {0.0, 1.0001};  // parted τ' = 1e-4 / 0.5 = 2e-4 s ago
  c.vpx = {-0.5, 0.0};
  c.run(true, true, 1e-3);
  // Missing impulse γ v_n (dt/2 - τ') over dt: 30 · (-0.5) · (0.5 - 0.2) = -4.5 N along n on
  // i's side: grain i is pulled towards j (+x), j towards i.
  EXPECT_NEAR(c.fx[0], 4.5, 1e-8);
  EXPECT_NEAR(c.fx[1], -4.5, 1e-8);
  EXPECT_EQ(c.touching, 0);
}

}  // namespace
}  // namespace rubble::sim::soft
