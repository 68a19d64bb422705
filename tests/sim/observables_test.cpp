#include "sim/observables.h"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "sim/random.h"

namespace rubble::sim {
namespace {

TEST(Observables, PsiMaxOfHalfAreaFraction) {
  // (1 - 0.5^1.5)/0.5 = 2 - 1/√2 = 1.29289...
  EXPECT_NEAR(psiMax(0.5), 2.0 - std::sqrt(0.5), 1e-12);
  EXPECT_NEAR(psiMax(0.5), 1.2929, 1e-4);
}

// Grains scattered uniformly over a disk (area-uniform radius), sizes independent of position.
void scatter(GrainModel& m, GrainState& s, std::size_t n, double rOuter, double rInner, bool large,
             Rng& rng) {
  for (std::size_t k = 0; k < n; ++k) {
    const double u = rng.uniform();
    const double r = std::sqrt(rInner * rInner + u * (rOuter * rOuter - rInner * rInner));
    const double th = rng.uniform(0.0, 2.0 * std::numbers::pi);
    m.add(large ? 1.0 : 0.5, large, 1.0, 1.0);
    s.x.push_back(r * std::cos(th));
    s.y.push_back(r * std::sin(th));
  }
}

TEST(Observables, MixedConfigurationHasPsiNearZero) {
  Rng rng(1);
  GrainModel m;
  GrainState s;
  scatter(m, s, 20000, 20.0, 0.0, true, rng);
  scatter(m, s, 80000, 20.0, 0.0, false, rng);
  EXPECT_NEAR(segregationPsi(m, s), 1.0, 0.01);
  EXPECT_NEAR(normalizedPsi(m, s), 0.0, 0.03);
}

TEST(Observables, RingOfLargeAroundSmallDiskHasPsiNearOne) {
  // Equal areas (20000 × 1² = 80000 × 0.5²): small in r < R/√2, large in R/√2 < r < R.
  Rng rng(2);
  GrainModel m;
  GrainState s;
  const double R = 20.0, Rs = R * std::sqrt(0.5);
  scatter(m, s, 80000, Rs, 0.0, false, rng);
  scatter(m, s, 20000, R, Rs, true, rng);
  EXPECT_NEAR(largeAreaFraction(m), 0.5, 1e-12);
  EXPECT_NEAR(normalizedPsi(m, s), 1.0, 0.01);
}

TEST(Observables, InvertedSegregationIsNegative) {
  Rng rng(3);
  GrainModel m;
  GrainState s;
  const double R = 20.0, Rl = R * std::sqrt(0.5);
  scatter(m, s, 20000, Rl, 0.0, true, rng);
  scatter(m, s, 80000, R, Rl, false, rng);
  EXPECT_LT(normalizedPsi(m, s), -0.9);
}

TEST(Observables, KineticEnergyAndCentreOfMass) {
  GrainModel m;
  m.add(1.0, true, 1.0, 1.0);        // m = 1, J = 0.5
  m.add(0.5, false, 1.0, INFINITY);  // m = 0.25, rotation frozen
  GrainState s;
  s.resize(2);
  s.x = {1.0, -4.0};
  s.vx = {2.0, 0.0};
  s.vy = {0.0, 4.0};
  s.omega = {2.0, 100.0};  // the frozen grain's ω carries no energy
  // ½·1·4 + ½·0.25·16 + ½·0.5·4 = 2 + 2 + 1
  EXPECT_DOUBLE_EQ(kineticEnergy(m, s), 5.0);
  EXPECT_DOUBLE_EQ(maxSpeed(s), 4.0);
  const CentreOfMass c = centreOfMass(m, s);
  EXPECT_DOUBLE_EQ(c.x, 0.0);  // (1·1 + 0.25·(-4)) / 1.25
  EXPECT_DOUBLE_EQ(c.vx, 2.0 / 1.25);
  EXPECT_DOUBLE_EQ(c.vy, 1.0 / 1.25);
  EXPECT_DOUBLE_EQ(c.kinetic, 0.5 * 1.25 * (c.vx * c.vx + c.vy * c.vy));
}

}  // namespace
}  // namespace rubble::sim
