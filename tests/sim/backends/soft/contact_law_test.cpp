// The stateless contact kernels of the soft backend against values worked out by hand
// (k_n = 1e4 N/m, γ = 30 kg/s, k_t = 2000 N/m, μ = 0.5 unless a test says otherwise).

#include "sim/backends/soft/contact_law.h"

#include <gtest/gtest.h>

#include <cmath>

namespace rubble::sim::soft {
namespace {

ContactParams params() { return {.kn = 1e4, .gamma = 30.0, .kt = 2000.0, .mu = 0.5}; }

TEST(NormalLaw, SpringPlusDashpotWhileClosing) {
  // δ = 0.01 m, v_n = 0.5 m/s: 1e4 · 0.01 + 30 · 0.5 = 100 + 15 = 115 N, for both laws.
  EXPECT_DOUBLE_EQ(NeverAttractive::force(params(), 0.01, 0.5), 115.0);
  EXPECT_DOUBLE_EQ(Attractive::force(params(), 0.01, 0.5), 115.0);
  // Opening at 2 m/s: 100 - 60 = 40 N, still pushing.
  EXPECT_DOUBLE_EQ(NeverAttractive::force(params(), 0.01, -2.0), 40.0);
  EXPECT_DOUBLE_EQ(Attractive::force(params(), 0.01, -2.0), 40.0);
}

TEST(NormalLaw, OnlyTheAttractiveLawPullsWhenOpeningFast) {
  // Opening at 5 m/s: 100 - 150 = -50 N. The default law stops at 0; the attractive one pulls.
  EXPECT_EQ(NeverAttractive::force(params(), 0.01, -5.0), 0.0);
  EXPECT_DOUBLE_EQ(Attractive::force(params(), 0.01, -5.0), -50.0);
  EXPECT_FALSE(NeverAttractive::kAttractive);
  EXPECT_TRUE(Attractive::kAttractive);
}

TEST(OnsetTime, AFreshOverlapBeganDeltaOverVnAgo) {
  // At 0.5 m/s an overlap of 1e-4 m took 2e-4 s to grow, less than dt = 5e-4 s.
  EXPECT_DOUBLE_EQ(onsetTime(1e-4, 0.5, 5e-4), 2e-4);
  // 3e-4 m would need 6e-4 s > dt: the contact began before the last step, so the whole step.
  EXPECT_EQ(onsetTime(3e-4, 0.5, 5e-4), 5e-4);
  // Exactly v_n dt is not fresh either (the condition is δ < v_n dt).
  EXPECT_EQ(onsetTime(2.5e-4, 0.5, 5e-4), 5e-4);
  // Not closing (v_n <= 0): no onset time can be inferred, the whole step.
  EXPECT_EQ(onsetTime(1e-4, 0.0, 5e-4), 5e-4);
  EXPECT_EQ(onsetTime(1e-4, -0.5, 5e-4), 5e-4);
}

TEST(Cundall, SticksBelowTheCoulombLimit) {
  // ξ = 1 mm: trial F_t = -2000 · 0.001 = -2 N, |F_t| < μ f_n = 0.5 · 10 = 5 N.
  const Tangential t = cundall(params(), 0.001, 10.0);
  EXPECT_DOUBLE_EQ(t.force, -2.0);
  EXPECT_EQ(t.xi, 0.001);
  EXPECT_FALSE(t.sliding);
}

TEST(Cundall, SlidesAtTheCapOpposingTheSlipAndShortensXi) {
  // ξ = +1 cm: trial -20 N beyond the 5 N cap: F_t = -5 N, ξ = μ f_n / k_t = 2.5 mm.
  const Tangential pos = cundall(params(), 0.01, 10.0);
  EXPECT_TRUE(pos.sliding);
  EXPECT_DOUBLE_EQ(pos.force, -5.0);
  EXPECT_DOUBLE_EQ(pos.xi, 0.0025);
  // ξ = -1 cm: the mirror image, F_t = +5 N, ξ = -2.5 mm (the force always opposes ξ).
  const Tangential neg = cundall(params(), -0.01, 10.0);
  EXPECT_TRUE(neg.sliding);
  EXPECT_DOUBLE_EQ(neg.force, 5.0);
  EXPECT_DOUBLE_EQ(neg.xi, -0.0025);
}

TEST(Cundall, TheLimitItselfCountsAsSliding) {
  // |k_t ξ| = μ f_n exactly (2000 · 0.0025 = 5 = 0.5 · 10): at the cap, so sliding, same force.
  const Tangential t = cundall(params(), 0.0025, 10.0);
  EXPECT_TRUE(t.sliding);
  EXPECT_DOUBLE_EQ(t.force, -5.0);
  EXPECT_DOUBLE_EQ(t.xi, 0.0025);
}

TEST(Cundall, NoNormalForceNoTangentialForce) {
  // f_n = 0 (the default law's force ended while the grains still overlap): the cap is 0, so
  // the spring lets go entirely and keeps no displacement.
  const Tangential t = cundall(params(), 0.003, 0.0);
  EXPECT_TRUE(t.sliding);
  EXPECT_EQ(t.force, 0.0);
  EXPECT_EQ(t.xi, 0.0);
}

TEST(Cundall, APullingDashpotHoldsNoFriction) {
  // f_n = -4 N (the attractive law at the end of a contact): the cap is μ max(f_n, 0) = 0.
  // A signed cap μ f_n = -2 N once gave |F_t| = 2 N even with no slip at all (ξ = 0).
  for (double xi : {0.0, 0.001, -0.002}) {
    const Tangential t = cundall(params(), xi, -4.0);
    EXPECT_EQ(t.force, 0.0) << xi;
    EXPECT_EQ(t.xi, 0.0) << xi;
    EXPECT_TRUE(t.sliding) << xi;
  }
}

TEST(Cundall, FrictionlessContactsNeverHoldAnyTangentialForce) {
  ContactParams p = params();
  p.mu = 0.0;
  const Tangential t = cundall(p, 0.004, 100.0);
  EXPECT_EQ(t.force, 0.0);
  EXPECT_EQ(t.xi, 0.0);
}

}  // namespace
}  // namespace rubble::sim::soft
