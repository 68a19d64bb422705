#pragma once
// Fits of the paper's phenomenology (docs/OBSERVABLES.md): Ψ(n) = Ψ∞ (1 - exp(-n/τ)) by nonlinear
// least squares (Levenberg–Marquardt, Eigen) with standard errors, and the one-parameter line
// α_S(μ) = 1 - μ/μ0 across runs (paper Fig. 8).

#include <string>
#include <vector>

namespace rubble::sim {

/// Result of the saturating-exponential fit. Only status == "ok" is a fit worth reporting;
/// "unresolved" is a rise whose τ the series does not pin down: only tauLow is worth reporting.
struct ExponentialFit {
  bool withOffset = false;                ///< fitted Ψ0 too (else Ψ0 = 0, the paper's form)
  double psi0 = 0.0;                      ///< Ψ0, the value at n = 0
  double psi0Error = 0.0;                 ///< its standard error
  std::string status = "too-few-points";  ///< ok | unresolved | step | no-trend | not-converged |
                                          ///< too-few-points
  std::string reason;                     ///< why the status is not ok
  double psiInf = 0.0;                    ///< Ψ∞
  double tau = 0.0;                       ///< τ [quakes]
  double psiInfError = 0.0;               ///< standard error of Ψ∞
  double tauError = 0.0;                  ///< standard error of τ [quakes]
  double correlation = 0.0;               ///< correlation coefficient of (Ψ∞, τ)
  double rmsResidual = 0.0;               ///< √(SSR / N)
  double rSquared = 0.0;                  ///< 1 - SSR / SST
  int points = 0;                         ///< data points used
  int iterations = 0;                     ///< LM iterations
  double span = 0.0;                      ///< quakes the data span, n_max - n_min
  double tauLow = 0.0;                    ///< 95 % profile-likelihood lower bound on τ [quakes]
  double tauHigh = 0.0;                   ///< upper bound [quakes]; +inf when none
  double residualCorrelation = 0.0;       ///< lag-1 autocorrelation ρ of the residuals
  double effectivePoints = 0.0;           ///< N_eff = N (1 - ρ)/(1 + ρ) in [p + 1, N] (eq. F1)
  double riseRatio = 0.0;                 ///< N_eff ln(SSR_const/SSR): the rise against a constant (eq. F3)
  double sampling = 0.0;                  ///< Δn: median spacing of the observations [quakes]
  bool ok() const { return status == "ok"; }
  /// A rise whose τ the series does not resolve ("τ ≳ tauLow, Ψ∞ not determined").
  bool unresolved() const { return status == "unresolved"; }
  /// Model value at n quakes.
  double at(double n) const;
};

/// Fits Ψ(n) = Ψ∞ (1 - e^{-n/τ}) (paper) or, withOffset, Ψ0 + (Ψ∞ - Ψ0)(1 - e^{-n/τ}) (for
/// piles whose initial mixture is not exactly Ψ = 0) to (n, psi). Standard errors from
/// s² (N/N_eff) (JᵀJ)⁻¹ with s² = SSR/(N - p) and N_eff the residuals' effective number of
/// independent points (eq. F1), and the 95 % profile-likelihood interval of τ with N_eff
/// (eq. F2; docs/OBSERVABLES.md). Reports "no-trend" when the data show no rise: the model fits
/// no better than a constant, N_eff ln(SSR_const/SSR) under χ²_k at 95 % (eq. F3); "step" when
/// the rise happens between observations: τ under 3 sampling intervals Δn, or its interval
/// reaching below one; "unresolved" when they show a rise but not its end: still straight (τ past
/// 10× the span), σ_τ > τ, no upper end to the τ interval, a span under 3 τ_high (95 % of the
/// rise for every τ the data allow), or Ψ∞ outside [Ψ0, 1] by more than 2σ (Ψ = 1 is full
/// segregation, paper eq. 4).
ExponentialFit fitSaturatingExponential(const std::vector<double>& n,
                                        const std::vector<double>& psi, bool withOffset = false);

/// The fit as every output words it (plot legends, report, shell): "Ψ∞ = 0.62 ± 0.01,
/// τ = 1350 ± 4" (with "Ψ₀ = …, " first for the offset form), "τ ≳ 12, Ψ∞ not determined"
/// when unresolved, else "no fit (status: reason)".
std::string describeFit(const ExponentialFit& fit);

/// α_S(μ) = 1 - μ/μ0 through (μ_i, α_i): least squares in u = 1/μ0.
struct SlidingLineFit {
  bool ok = false;
  double mu0 = 0.0;       ///< μ0
  double mu0Error = 0.0;  ///< standard error of μ0 (propagated from u)
  int points = 0;
};
SlidingLineFit fitSlidingLine(const std::vector<double>& mu, const std::vector<double>& alpha);

}  // namespace rubble::sim
