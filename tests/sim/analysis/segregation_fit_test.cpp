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

// AR(1) noise of stationary standard deviation sigma and lag-1 correlation rho: Ψ's own
// fluctuations wander over many quakes, as in the campaign's series (ρ = 0.8-0.99).
std::vector<double> correlatedNoise(Rng& rng, std::size_t count, double sigma, double rho) {
  std::vector<double> e(count);
  double x = sigma * gauss(rng);
  for (std::size_t i = 0; i < count; ++i) {
    e[i] = x;
    x = rho * x + std::sqrt(1.0 - rho * rho) * sigma * gauss(rng);
  }
  return e;
}

TEST(SegregationFit, CorrelatedNoiseWidensTheErrorsToTheRealScatter) {
  // A true exponential (Ψ∞ = 0.8, τ = 60) under AR(1) noise with ρ = 0.9 over 10 τ: the fit
  // stays determined, and its errors are the real scatter: the mean squared pull is near 1,
  // where the independent-residual errors s² (JᵀJ)⁻¹ would give (1 + ρ)/(1 - ρ) = 19.
  int ok = 0, inside = 0;
  double sumPull2 = 0.0, sumNeff = 0.0;
  const auto n = quakes(600);
  for (std::uint64_t seed = 1; seed <= 40; ++seed) {
    Rng rng(300 + seed);
    const auto e = correlatedNoise(rng, n.size(), 0.01, 0.9);
    std::vector<double> y;
    for (std::size_t i = 0; i < n.size(); ++i) y.push_back(0.8 * (1 - std::exp(-n[i] / 60.0)) + e[i]);
    const ExponentialFit f = fitSaturatingExponential(n, y);
    if (!f.ok()) continue;
    ++ok;
    const double pullA = (f.psiInf - 0.8) / f.psiInfError, pullT = (f.tau - 60.0) / f.tauError;
    inside += std::abs(pullA) < 3 && std::abs(pullT) < 3;
    sumPull2 += pullA * pullA + pullT * pullT;
    sumNeff += f.effectivePoints;
  }
  ASSERT_EQ(ok, 40);
  EXPECT_GE(inside, 37);
  EXPECT_GT(sumPull2 / 80.0, 0.3);
  EXPECT_LT(sumPull2 / 80.0, 2.5);
  // N (1 - ρ)/(1 + ρ) = 601 · 0.1/1.9 = 32 for the noise itself.
  EXPECT_NEAR(sumNeff / 40.0, 32.0, 16.0);
}

TEST(SegregationFit, AFlatSeriesWithWanderingNoiseIsNotARise) {
  // No rise at all, noise that wanders (ρ = 0.95) over 150 quakes: its excursions look like
  // slow rises and plateaus to independent-residual statistics; none may pass as a fit.
  const auto n = quakes(150);
  int determined = 0;
  for (std::uint64_t seed = 1; seed <= 40; ++seed) {
    Rng rng(500 + seed);
    const auto e = correlatedNoise(rng, n.size(), 0.01, 0.95);
    std::vector<double> y;
    for (std::size_t i = 0; i < n.size(); ++i) y.push_back(-0.05 + e[i]);
    for (bool offset : {false, true}) {
      const ExponentialFit f = fitSaturatingExponential(n, y, offset);
      determined += f.ok();
      EXPECT_FALSE(f.ok()) << "seed " << seed << " offset " << offset << ": " << describeFit(f);
    }
  }
  EXPECT_EQ(determined, 0);
}

TEST(SegregationFit, AStraightRiseIsUnresolvedWithALowerBoundNotNoTrend) {
  // Ψ rising by 0.6 in a straight line over 600 quakes under wandering noise (ρ = 0.9): a plain
  // rise whose end is not seen. Ψ∞ and τ are degenerate there (only Ψ∞/τ is fixed), so Ψ∞'s
  // standard error is huge; the rise itself must still count (eq. F3): unresolved, with a τ
  // lower bound of the order of the span (a shorter τ would have bent the data), never no-trend.
  const auto n = quakes(600);
  for (std::uint64_t seed = 1; seed <= 10; ++seed) {
    Rng rng(700 + seed);
    const auto e = correlatedNoise(rng, n.size(), 0.01, 0.9);
    std::vector<double> y;
    for (std::size_t i = 0; i < n.size(); ++i) y.push_back(0.001 * n[i] + e[i]);
    for (bool offset : {false, true}) {
      const ExponentialFit f = fitSaturatingExponential(n, y, offset);
      EXPECT_EQ(f.status, "unresolved") << "seed " << seed << " offset " << offset << ": "
                                        << f.reason;
      EXPECT_GT(f.riseRatio, 5.99);
      // The truth is τ = ∞, so any finite lower bound holds it; it must not be tiny (found).
      EXPECT_GT(f.tauLow, 200.0) << describeFit(f);
      EXPECT_GT(f.tauHigh, 3.0 * 600.0) << f.tauHigh;
    }
  }
}

TEST(SegregationFit, APlateauAtFullSegregationWithinItsErrorsIsDetermined) {
  // Ψ∞ = 1 exactly (full segregation), τ = 100 over 1000 quakes: about half the fits put Ψ∞ a
  // little above 1. Within 2 standard errors of 1 that is the bound seen through the noise, and
  // the fit stands (a 2σ test refuses ~2.5 % of true plateaus at 1); a plateau at 1.1 lies past
  // it by many errors and is unresolved.
  const auto n = quakes(1000);
  int above = 0, ok = 0;
  for (std::uint64_t seed = 1; seed <= 20; ++seed) {
    Rng rng(900 + seed);
    std::vector<double> y, high;
    for (double q : n) {
      const double noise = 0.02 * gauss(rng);
      y.push_back(1.0 - std::exp(-q / 100.0) + noise);
      high.push_back(1.1 * (1.0 - std::exp(-q / 100.0)) + noise);
    }
    const ExponentialFit f = fitSaturatingExponential(n, y);
    ok += f.ok();
    above += f.ok() && f.psiInf > 1.0;
    const ExponentialFit g = fitSaturatingExponential(n, high);
    EXPECT_EQ(g.status, "unresolved") << "seed " << seed << ": " << describeFit(g);
    EXPECT_NE(g.reason.find("outside [Psi_0, 1]"), std::string::npos) << g.reason;
  }
  EXPECT_GE(ok, 18);
  EXPECT_GE(above, 4);  // the clause was exercised: these failed under the rule without errors
}

TEST(SegregationFit, AOneQuakeJumpIsAStepNotARise) {
  // Ψ jumps by 0.05 between quake 0 and quake 1 and stays (small white noise): whatever the
  // form, no τ is resolved — neither a determined fit nor a lower bound on τ.
  const auto n = quakes(150);
  for (std::uint64_t seed = 1; seed <= 10; ++seed) {
    Rng rng(700 + seed);
    std::vector<double> y;
    for (double q : n) y.push_back((q >= 1 ? 0.05 : 0.0) + 0.002 * gauss(rng));
    for (bool offset : {false, true}) {
      const ExponentialFit f = fitSaturatingExponential(n, y, offset);
      EXPECT_FALSE(f.ok()) << "seed " << seed << ": " << describeFit(f);
      EXPECT_FALSE(f.unresolved()) << "seed " << seed << ": " << describeFit(f);
    }
  }
}

TEST(SegregationFit, ARiseOverTwoQuakesIsAStep) {
  // A clean exponential with τ = 1.5 quakes: the data do follow it, but its whole rise lies in
  // the first two observations, which a step fits as well: "step", not a determined τ.
  const auto n = quakes(100);
  Rng rng(9);
  std::vector<double> y;
  for (double q : n) y.push_back(0.06 * (1 - std::exp(-q / 1.5)) + 0.001 * gauss(rng));
  const ExponentialFit f = fitSaturatingExponential(n, y);
  EXPECT_EQ(f.status, "step") << describeFit(f);
  EXPECT_DOUBLE_EQ(f.sampling, 1.0);
}

TEST(SegregationFit, TheSamplingIntervalScalesTheStepRule) {
  // The same rise (τ = 8 quakes) seen every quake is resolved; seen every 5 quakes it lies
  // within two observations and is a step.
  std::vector<double> every, sparse, yEvery, ySparse;
  for (int q = 0; q <= 200; ++q) {
    const double v = 0.3 * (1 - std::exp(-q / 8.0)) + 0.001 * std::sin(1.7 * q);
    every.push_back(q);
    yEvery.push_back(v);
    if (q % 5 == 0) {
      sparse.push_back(q);
      ySparse.push_back(v);
    }
  }
  const ExponentialFit a = fitSaturatingExponential(every, yEvery);
  EXPECT_TRUE(a.ok()) << describeFit(a);
  EXPECT_NEAR(a.tau, 8.0, 0.5);
  const ExponentialFit b = fitSaturatingExponential(sparse, ySparse);
  EXPECT_DOUBLE_EQ(b.sampling, 5.0);
  EXPECT_EQ(b.status, "step") << describeFit(b);
}

TEST(SegregationFit, AFastTransientBeforeASlowRiseIsNotItsPlateau) {
  // Two time scales: a re-settling of 0.03 with τ1 = 15 quakes and the segregation itself, 0.9
  // with τ2 = 1350, seen over 150 quakes with wandering noise. The asymptote is Ψ∞ = 0.87;
  // the first 150 quakes cannot show it, so no fit may claim one.
  const auto n = quakes(150);
  for (std::uint64_t seed = 1; seed <= 20; ++seed) {
    Rng rng(900 + seed);
    const auto e = correlatedNoise(rng, n.size(), 0.002, 0.85);
    std::vector<double> y;
    for (std::size_t i = 0; i < n.size(); ++i)
      y.push_back(-0.06 + 0.03 * (1 - std::exp(-n[i] / 15.0)) +
                  0.9 * (1 - std::exp(-n[i] / 1350.0)) + e[i]);
    const ExponentialFit f = fitSaturatingExponential(n, y, true);
    EXPECT_FALSE(f.ok()) << "seed " << seed << ": " << describeFit(f);
  }
}

TEST(SegregationFit, AnEarlyPlateauOfTheCampaignIsUnresolved) {
  // Ψ of docs/results/fig9_10 run 008 (μ = 0.5, J* = 1e2, seed 3, 150 quakes): once shown as
  // "Ψ∞ = −0.031 ± 0.0005, τ = 49 ± 2", an early plateau its seeds 1-2 do not have
  // (τ ≳ 83-107). The series spans 3.1 τ, but not 3 τ for the τ its 95 % interval allows.
  const std::vector<double> psi = {
      -0.06921, -0.06655, -0.06451, -0.06393, -0.06331, -0.06305, -0.06182, -0.06144,
      -0.06020, -0.05873, -0.05689, -0.05480, -0.05318, -0.05483, -0.05455, -0.05468,
      -0.05396, -0.05242, -0.05283, -0.05226, -0.05199, -0.05100, -0.05077, -0.05084,
      -0.05079, -0.04897, -0.04957, -0.04936, -0.04841, -0.04946, -0.04767, -0.04974,
      -0.04815, -0.04828, -0.04727, -0.04725, -0.04695, -0.04735, -0.04579, -0.04485,
      -0.04456, -0.04526, -0.04463, -0.04404, -0.04350, -0.04280, -0.04234, -0.04214,
      -0.04293, -0.04272, -0.04167, -0.04263, -0.04252, -0.04153, -0.04197, -0.04049,
      -0.04039, -0.03953, -0.04179, -0.04044, -0.03929, -0.03918, -0.04033, -0.03974,
      -0.04025, -0.04095, -0.04121, -0.04131, -0.04127, -0.04146, -0.04069, -0.04107,
      -0.03983, -0.04020, -0.04068, -0.03969, -0.04000, -0.04094, -0.04109, -0.03882,
      -0.03925, -0.03967, -0.03922, -0.03866, -0.03838, -0.03808, -0.03676, -0.03711,
      -0.03749, -0.03765, -0.03745, -0.03824, -0.03809, -0.03839, -0.03830, -0.03853,
      -0.03788, -0.03774, -0.03786, -0.03613, -0.03614, -0.03726, -0.03662, -0.03780,
      -0.03765, -0.03813, -0.03733, -0.03857, -0.03832, -0.03580, -0.03681, -0.03493,
      -0.03446, -0.03487, -0.03465, -0.03257, -0.03267, -0.03332, -0.03407, -0.03268,
      -0.03335, -0.03308, -0.03263, -0.03148, -0.03148, -0.03200, -0.03243, -0.03297,
      -0.03326, -0.03288, -0.03210, -0.03228, -0.03258, -0.03160, -0.03181, -0.03237,
      -0.03152, -0.03283, -0.03173, -0.03187, -0.03162, -0.03268, -0.03239, -0.03220,
      -0.03228, -0.03109, -0.03159, -0.03214, -0.03117, -0.03146, -0.03214,
  };
  const ExponentialFit f = fitSaturatingExponential(quakes(150), psi, true);
  EXPECT_EQ(f.status, "unresolved") << describeFit(f) << " " << f.reason;
  EXPECT_GT(f.effectivePoints, 4.0);
  EXPECT_LT(f.effectivePoints, 151.0 / 3.0);  // the residuals wander: ρ > 0.5
  EXPECT_GT(3.0 * f.tauHigh, 150.0);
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
