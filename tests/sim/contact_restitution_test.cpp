#include "sim/contact_restitution.h"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

namespace rubble::sim {
namespace {

// The often-quoted e ≈ 0.23 for two R = 0.5 grains and 0.51 for two R = 1 grains with an
// attractive dashpot (k_n = 1e4, γ = 30, m = R²).
TEST(LinearContact, AttractiveMatchesClosedForm) {
  const double mEff05 = effectiveMass(0.25, 0.25);
  const auto s = linearContact(1e4, 30.0, mEff05, true);
  const double beta = 30.0 / (2.0 * std::sqrt(1e4 * mEff05));
  EXPECT_NEAR(s.restitution, std::exp(-std::numbers::pi * beta / std::sqrt(1 - beta * beta)),
              1e-14);
  EXPECT_NEAR(s.restitution, 0.23, 0.01);
  EXPECT_NEAR(linearContact(1e4, 30.0, effectiveMass(1, 1), true).restitution, 0.51, 0.01);
  EXPECT_NEAR(s.forceDuration, std::numbers::pi / std::sqrt(1e4 / mEff05 * (1 - beta * beta)),
              1e-14);
}

// Integrates m δ'' = -max(0, k δ + γ δ') with tiny RK4 steps, independently of the closed form.
LinearContactSolution integrateNeverAttractive(double k, double g, double m) {
  double d = 0.0, v = 1.0, t = 0.0, tForce = -1.0;
  const double h = 1e-7;
  auto acc = [&](double dd, double vv) { return -std::max(0.0, k * dd + g * vv) / m; };
  while (d >= 0.0 || t == 0.0) {
    const double k1d = v, k1v = acc(d, v);
    const double k2d = v + 0.5 * h * k1v, k2v = acc(d + 0.5 * h * k1d, v + 0.5 * h * k1v);
    const double k3d = v + 0.5 * h * k2v, k3v = acc(d + 0.5 * h * k2d, v + 0.5 * h * k2v);
    const double k4d = v + h * k3v, k4v = acc(d + h * k3d, v + h * k3v);
    d += h / 6 * (k1d + 2 * k2d + 2 * k3d + k4d);
    v += h / 6 * (k1v + 2 * k2v + 2 * k3v + k4v);
    t += h;
    if (tForce < 0 && k * d + g * v <= 0.0) tForce = t;
  }
  return {-v, tForce, t};
}

TEST(LinearContact, NeverAttractiveMatchesDirectIntegration) {
  for (double mEff :
       {effectiveMass(0.16, 0.16), effectiveMass(0.25, 1.0), effectiveMass(1.44, 1.44)}) {
    const auto exact = linearContact(1e4, 30.0, mEff, false);
    const auto num = integrateNeverAttractive(1e4, 30.0, mEff);
    EXPECT_NEAR(exact.restitution, num.restitution, 1e-5) << mEff;
    EXPECT_NEAR(exact.forceDuration, num.forceDuration, 2e-7) << mEff;
    EXPECT_NEAR(exact.overlapDuration, num.overlapDuration, 2e-7) << mEff;
    // The force ends before the overlap, so less energy is lost than with the attractive law.
    EXPECT_GT(exact.restitution, linearContact(1e4, 30.0, mEff, true).restitution);
    EXPECT_LT(exact.forceDuration, exact.overlapDuration);
  }
}

TEST(LinearContact, UndampedIsElasticHalfPeriod) {
  const auto s = linearContact(1e4, 0.0, 0.5, false);
  EXPECT_NEAR(s.restitution, 1.0, 1e-12);
  EXPECT_NEAR(s.forceDuration, std::numbers::pi * std::sqrt(0.5 / 1e4), 1e-12);
}

}  // namespace
}  // namespace rubble::sim
