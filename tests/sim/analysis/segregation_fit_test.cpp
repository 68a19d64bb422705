#include "sim/analysis/segregation_fit.h"

#include <gtest/gtest.h>

#include <cmath>

#include "sim/random.h"

namespace rubble::sim {
namespace {

std::vector<double> quakes(int count) {
  std::vector<double> n;
  for (int i = 0; i <= count; ++i) n.push_back(i);
  return n;
}

// Gaussian noise from two uniforms (Box–Muller), deterministic.
double gauss(Rng& rng) {
  return std::sqrt(-2.0 * std::log(1.0 - rng.uniform())) *
         std::cos(2 * 3.141592653589793 * rng.uniform());
}

TEST(SegregationFit, RecoversParametersWithinItsOwnErrors) {
  // 40 noisy series: the truth lies within 3 reported σ in (nearly) all of them, and the
  // reported σ is the real scatter (not inflated to pass).
  int inside = 0;
  double sumPull2 = 0.0;
  for (std::uint64_t seed = 1; seed <= 40; ++seed) {
    Rng rng(seed);
    const auto n = quakes(300);
    std::vector<double> y;
    for (double q : n) y.push_back(0.8 * (1 - std::exp(-q / 90.0)) + 0.02 * gauss(rng));
    const ExponentialFit f = fitSaturatingExponential(n, y);
    ASSERT_TRUE(f.ok()) << f.status << " " << f.reason;
    const double pullA = (f.psiInf - 0.8) / f.psiInfError, pullT = (f.tau - 90.0) / f.tauError;
    inside += std::abs(pullA) < 3 && std::abs(pullT) < 3;
    sumPull2 += pullA * pullA + pullT * pullT;
    EXPECT_NEAR(f.rmsResidual, 0.02, 0.004);
  }
  EXPECT_GE(inside, 38);
  EXPECT_NEAR(sumPull2 / 80.0, 1.0, 0.4);  // mean squared pull ≈ 1 when errors are right
}

TEST(SegregationFit, ExactDataExactParameters) {
  const auto n = quakes(1500);  // past 3 τ: the plateau is seen
  std::vector<double> y;
  for (double q : n) y.push_back(0.93 * (1 - std::exp(-q / 450.0)));
  const ExponentialFit f = fitSaturatingExponential(n, y);
  ASSERT_TRUE(f.ok()) << f.reason;
  EXPECT_NEAR(f.psiInf, 0.93, 1e-6);
  EXPECT_NEAR(f.tau, 450.0, 1e-3);
  EXPECT_NEAR(f.at(100.0), 0.93 * (1 - std::exp(-100.0 / 450.0)), 1e-9);
}

TEST(SegregationFit, NoTrendIsReportedAsSuch) {
  Rng rng(5);
  const auto n = quakes(100);
  std::vector<double> zero, constant;
  for (std::size_t i = 0; i < n.size(); ++i) {
    zero.push_back(0.02 * gauss(rng));
    constant.push_back(-0.06 + 0.02 * gauss(rng));
  }
  const ExponentialFit a = fitSaturatingExponential(n, zero);
  EXPECT_EQ(a.status, "no-trend") << a.reason << " psiInf " << a.psiInf << " tau " << a.tau;
  const ExponentialFit b = fitSaturatingExponential(n, constant);
  EXPECT_EQ(b.status, "no-trend") << b.reason << " psiInf " << b.psiInf << " tau " << b.tau;
  EXPECT_FALSE(b.ok());
}

TEST(SegregationFit, StraightLineHasNoSaturation) {
  const auto n = quakes(50);
  std::vector<double> y;
  for (double q : n) y.push_back(0.001 * q);
  const ExponentialFit f = fitSaturatingExponential(n, y);
  EXPECT_FALSE(f.ok()) << f.psiInf << " " << f.tau;
}

TEST(SegregationFit, OffsetFormRecoversTheStartingValue) {
  Rng rng(8);
  const auto n = quakes(400);
  std::vector<double> y;
  for (double q : n)
    y.push_back(-0.06 + (0.7 + 0.06) * (1 - std::exp(-q / 120.0)) + 0.01 * gauss(rng));
  const ExponentialFit f = fitSaturatingExponential(n, y, true);
  ASSERT_TRUE(f.ok()) << f.reason;
  EXPECT_NEAR(f.psi0, -0.06, 3 * f.psi0Error);
  EXPECT_NEAR(f.psiInf, 0.7, 3 * f.psiInfError);
  EXPECT_NEAR(f.tau, 120.0, 3 * f.tauError);
}

TEST(SegregationFit, ProfileIntervalCoversTheTruth) {
  // The 95 % profile-likelihood interval of τ holds the true τ in about 95 % of noisy series.
  int covered = 0;
  for (std::uint64_t seed = 1; seed <= 40; ++seed) {
    Rng rng(100 + seed);
    const auto n = quakes(300);
    std::vector<double> y;
    for (double q : n) y.push_back(0.8 * (1 - std::exp(-q / 90.0)) + 0.02 * gauss(rng));
    const ExponentialFit f = fitSaturatingExponential(n, y);
    ASSERT_TRUE(f.ok()) << f.status << " " << f.reason;
    EXPECT_LT(f.tauLow, f.tau);
    EXPECT_GT(f.tauHigh, f.tau);
    covered += f.tauLow <= 90.0 && 90.0 <= f.tauHigh;
  }
  EXPECT_GE(covered, 35);
  EXPECT_LE(covered, 40);
}

TEST(SegregationFit, ASeriesShorterThanThreeTauIsUnresolved) {
  // τ = 450 seen over 200 quakes: the fit converges, but the plateau is nowhere in the data.
  Rng rng(3);
  const auto n = quakes(200);
  std::vector<double> y;
  for (double q : n) y.push_back(0.93 * (1 - std::exp(-q / 450.0)) + 0.005 * gauss(rng));
  const ExponentialFit f = fitSaturatingExponential(n, y);
  EXPECT_EQ(f.status, "unresolved") << f.reason << " tau " << f.tau;
  EXPECT_FALSE(f.ok());
  EXPECT_GT(f.tauLow, 50.0);
  EXPECT_LT(f.tauLow, 450.0);
  EXPECT_EQ(describeFit(f).rfind("τ ≳ ", 0), 0u) << describeFit(f);
  EXPECT_NE(describeFit(f).find("Ψ∞ not determined"), std::string::npos) << describeFit(f);
}

TEST(SegregationFit, TheReadmeDemoSeriesIsUnresolved) {
  // Ψ of the first 20 quakes of assets/scenes/reference.toml (scripts/demo, seed 1): once
  // printed as "Ψ∞ = −0.033 ± 0.002, τ = 10 ± 2", where 2000 quakes give τ ≈ 1350.
  const std::vector<double> psi = {-0.06219, -0.05886, -0.05585, -0.05312, -0.04877, -0.04786,
                                   -0.04830, -0.04777, -0.04621, -0.04566, -0.04277, -0.04398,
                                   -0.04239, -0.04139, -0.04052, -0.03887, -0.04072, -0.03855,
                                   -0.03613, -0.03668, -0.03598};
  const ExponentialFit f = fitSaturatingExponential(quakes(20), psi, true);
  EXPECT_EQ(f.status, "unresolved") << f.reason << " tau " << f.tau;
  EXPECT_EQ(describeFit(f).rfind("τ ≳ ", 0), 0u) << describeFit(f);
}

TEST(SegregationFit, AFallBelowPsi0IsNotAPlateau) {
  // Ψ falling from 0 to -0.3: a clean exponential, but Ψ∞ < Ψ0 is no segregation plateau.
  const auto n = quakes(200);
  std::vector<double> y;
  for (double q : n) y.push_back(-0.3 * (1 - std::exp(-q / 20.0)));
  const ExponentialFit f = fitSaturatingExponential(n, y);
  EXPECT_EQ(f.status, "unresolved") << f.reason;
  EXPECT_NE(f.reason.find("outside [Psi_0, 1]"), std::string::npos) << f.reason;
}

TEST(SegregationFit, TooFewPoints) {
  EXPECT_EQ(fitSaturatingExponential({0, 1, 2}, {0, 0.1, 0.2}).status, "too-few-points");
}

TEST(SlidingLine, RecoversMu0) {
  std::vector<double> mu = {0.1, 0.3, 0.5, 0.8, 1.0}, alpha;
  for (double m : mu) alpha.push_back(1.0 - m / 1.3);
  const SlidingLineFit f = fitSlidingLine(mu, alpha);
  ASSERT_TRUE(f.ok);
  EXPECT_NEAR(f.mu0, 1.3, 1e-12);
  EXPECT_NEAR(f.mu0Error, 0.0, 1e-9);
}

}  // namespace
}  // namespace rubble::sim
