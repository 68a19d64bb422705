#pragma once
// Fits of the paper's phenomenology (docs/OBSERVABLES.md): Ψ(n) = Ψ∞ (1 - exp(-n/τ)) by nonlinear
// least squares (Levenberg–Marquardt, Eigen) with standard errors, and the one-parameter line
// α_S(μ) = 1 - μ/μ0 across runs (paper Fig. 8).

#include <string>
#include <vector>

namespace rubble::sim {

/// Result of the saturating-exponential fit. Only status == "ok" is a fit worth reporting.
struct ExponentialFit {
  bool withOffset = false;                ///< fitted Ψ0 too (else Ψ0 = 0, the paper's form)
  double psi0 = 0.0;                      ///< Ψ0, the value at n = 0
  double psi0Error = 0.0;                 ///< its standard error
  std::string status = "too-few-points";  ///< ok | no-trend | not-converged | too-few-points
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
  bool ok() const { return status == "ok"; }
  /// Model value at n quakes.
  double at(double n) const;
};

/// Fits Ψ(n) = Ψ∞ (1 - e^{-n/τ}) (paper) or, withOffset, Ψ0 + (Ψ∞ - Ψ0)(1 - e^{-n/τ}) (for
/// piles whose initial mixture is not exactly Ψ = 0) to (n, psi). Standard errors from
/// s² (JᵀJ)⁻¹ with s² = SSR/(N - p). Reports "no-trend" when the data do not determine a rise:
/// |Ψ∞ - Ψ0| < 2σ, τ shorter than one quake (a constant), τ longer than 10× the span (a straight
/// line), or a relative error on τ above 100 %.
ExponentialFit fitSaturatingExponential(const std::vector<double>& n,
                                        const std::vector<double>& psi, bool withOffset = false);

/// α_S(μ) = 1 - μ/μ0 through (μ_i, α_i): least squares in u = 1/μ0.
struct SlidingLineFit {
  bool ok = false;
  double mu0 = 0.0;       ///< μ0
  double mu0Error = 0.0;  ///< standard error of μ0 (propagated from u)
  int points = 0;
};
SlidingLineFit fitSlidingLine(const std::vector<double>& mu, const std::vector<double>& alpha);

}  // namespace rubble::sim
