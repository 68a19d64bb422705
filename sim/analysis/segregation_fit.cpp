#include "sim/analysis/segregation_fit.h"

#include <Eigen/Dense>
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>
#include <vector>

namespace rubble::sim {

namespace {

// Residuals r_i = model(n_i) - ψ_i and Jacobian. Parameters p = (Ψ∞, τ) or (Ψ∞, τ, Ψ0) for the
// model Ψ0 + (Ψ∞ - Ψ0)(1 - e^{-n/τ}) (Ψ0 = 0 in the paper's form):
// ∂/∂Ψ∞ = 1 - e, ∂/∂τ = -(Ψ∞ - Ψ0)(n/τ²) e, ∂/∂Ψ0 = e, with e = e^{-n/τ}.
void evaluate(const Eigen::VectorXd& n, const Eigen::VectorXd& y, const Eigen::VectorXd& p,
              Eigen::VectorXd& r, Eigen::MatrixXd& J) {
  const bool offset = p.size() == 3;
  const double p0 = offset ? p[2] : 0.0;
  for (Eigen::Index i = 0; i < n.size(); ++i) {
    const double e = std::exp(-n[i] / p[1]);
    r[i] = p0 + (p[0] - p0) * (1.0 - e) - y[i];
    J(i, 0) = 1.0 - e;
    J(i, 1) = -(p[0] - p0) * n[i] / (p[1] * p[1]) * e;
    if (offset) J(i, 2) = e;
  }
}

// The residual sum of squares at a fixed τ, minimised over the rest: for fixed τ the model is
// linear in Ψ∞ (and Ψ0), y = Ψ0 e + Ψ∞ (1 - e) with e = e^{-n/τ}, so its minimum is a linear
// least-squares fit. τ = +inf is the limit τ → ∞, where (1 - e) → n/τ: a straight line (through
// the origin in the paper's form); the scale of n/τ is absorbed by the free coefficient.
double profileSsr(const Eigen::VectorXd& n, const Eigen::VectorXd& y, double tau, bool offset) {
  const Eigen::Index m = n.size();
  Eigen::MatrixXd a(m, offset ? 2 : 1);
  for (Eigen::Index i = 0; i < m; ++i) {
    const double rise = std::isinf(tau) ? n[i] : 1.0 - std::exp(-n[i] / tau);
    a(i, 0) = rise;
    if (offset) a(i, 1) = 1.0 - (std::isinf(tau) ? 0.0 : rise);
  }
  const Eigen::VectorXd coef = a.colPivHouseholderQr().solve(y);
  return (a * coef - y).squaredNorm();
}

// The 95 % profile-likelihood interval of τ: the τ whose profile SSR stays within
// SSR_min e^{3.84/N_eff} (a likelihood ratio of χ²₁ = 3.84 with σ² estimated from the data,
// N_eff the effective number of independent points, eq. F1),
// searched on a log grid from the best τ outwards and refined by bisection. An end that is not
// reached within 10⁴ of the best τ (or, above, where the straight line of τ → ∞ is inside) is
// open: 0 below, +inf above.
void profileInterval(const Eigen::VectorXd& n, const Eigen::VectorXd& y, bool offset,
                     ExponentialFit& fit, double ssrMin, double span) {
  // The likelihood ratio with the residuals' effective number of independent points (eq. F2 of
  // docs/OBSERVABLES.md): correlated residuals carry less information than N independent ones.
  const double limit = ssrMin * std::exp(3.84 / fit.effectivePoints) + 1e-300;
  auto inside = [&](double tau) { return profileSsr(n, y, tau, offset) <= limit; };
  // A straight-line rise puts the best τ far past the data (10⁹ quakes and more), where the
  // profile is flat; the lower end is then searched from the first decade above 10× the span
  // that is inside, so that the grid below reaches it.
  double from = fit.tau;
  for (double t = 10.0 * span; t < fit.tau; t *= 10.0)
    if (inside(t)) {
      from = t;
      break;
    }
  auto bound = [&](double direction) {
    double in = direction < 0 ? from : fit.tau;
    for (int k = 1; k <= 80; ++k) {
      double out = (direction < 0 ? from : fit.tau) * std::pow(10.0, direction * k / 20.0);
      if (!inside(out)) {
        for (int b = 0; b < 40; ++b) {  // bisection in log τ
          const double mid = std::sqrt(in * out);
          if (inside(mid))
            in = mid;
          else
            out = mid;
        }
        return in;
      }
      in = out;
    }
    return direction < 0 ? 0.0 : std::numeric_limits<double>::infinity();
  };
  fit.tauLow = bound(-1.0);
  fit.tauHigh = inside(std::numeric_limits<double>::infinity())
                    ? std::numeric_limits<double>::infinity()
                    : bound(1.0);
}

}  // namespace

double ExponentialFit::at(double n) const {
  return psi0 + (psiInf - psi0) * (1.0 - std::exp(-n / tau));
}

ExponentialFit fitSaturatingExponential(const std::vector<double>& nIn,
                                        const std::vector<double>& yIn, bool withOffset) {
  ExponentialFit fit;
  fit.withOffset = withOffset;
  const Eigen::Index m = static_cast<Eigen::Index>(std::min(nIn.size(), yIn.size()));
  const Eigen::Index np = withOffset ? 3 : 2;
  fit.points = static_cast<int>(m);
  if (m < np + 2) {
    fit.reason = "needs at least " + std::to_string(np + 2) + " points";
    return fit;
  }
  Eigen::VectorXd n(m), y(m);
  for (Eigen::Index i = 0; i < m; ++i) {
    n[i] = nIn[static_cast<std::size_t>(i)];
    y[i] = yIn[static_cast<std::size_t>(i)];
  }
  const double span = n.maxCoeff() - n.minCoeff();
  // Start: Ψ∞ from the last fifth of the data, Ψ0 from the first point, τ where the data first
  // pass (1 - 1/e) of the way.
  const Eigen::Index tail = std::max<Eigen::Index>(1, m / 5);
  Eigen::VectorXd p(np);
  p[0] = y.tail(tail).mean();
  p[1] = std::max(1.0, span / 3.0);
  const double start = withOffset ? y[0] : 0.0;
  if (withOffset) p[2] = start;
  for (Eigen::Index i = 0; i < m; ++i)
    if (std::abs(y[i] - start) >= (1.0 - std::exp(-1.0)) * std::abs(p[0] - start) && n[i] > 0) {
      p[1] = std::max(0.5, n[i]);
      break;
    }
  if (p[0] == start) p[0] = start + 1e-3;
  const double tauFloor = 1e-3 * std::max(1.0, span);
  Eigen::VectorXd r(m);
  Eigen::MatrixXd J(m, np);
  evaluate(n, y, p, r, J);
  double ssr = r.squaredNorm(), lambda = 1e-3;
  bool converged = false;
  for (fit.iterations = 0; fit.iterations < 300; ++fit.iterations) {
    const Eigen::MatrixXd jtj = J.transpose() * J;
    const Eigen::VectorXd g = J.transpose() * r;
    Eigen::MatrixXd a = jtj;
    a.diagonal() += lambda * jtj.diagonal().cwiseMax(1e-12);
    const Eigen::VectorXd step = a.ldlt().solve(-g);
    Eigen::VectorXd trial = p + step;
    trial[1] = std::max(trial[1], tauFloor);  // τ > 0
    Eigen::VectorXd rt(m);
    Eigen::MatrixXd Jt(m, np);
    evaluate(n, y, trial, rt, Jt);
    const double ssrTrial = rt.squaredNorm();
    if (ssrTrial < ssr) {
      p = trial;
      r = rt;
      J = Jt;
      ssr = ssrTrial;
      lambda = std::max(lambda / 3.0, 1e-12);
      if (step.norm() <= 1e-10 * (p.norm() + 1e-10)) {
        converged = true;
        break;
      }
    } else {
      lambda *= 4.0;
      if (lambda > 1e12) {  // no downhill step left: at the minimum to machine precision
        converged = true;
        break;
      }
    }
  }
  fit.psiInf = p[0];
  fit.tau = p[1];
  if (withOffset) fit.psi0 = p[2];
  const double mean = y.mean();
  const double sst = (y.array() - mean).square().sum();
  fit.rmsResidual = std::sqrt(ssr / static_cast<double>(m));
  fit.rSquared = sst > 0 ? 1.0 - ssr / sst : 0.0;
  // The residuals of a Ψ series are not independent: Ψ wanders on a time scale of many quakes
  // (lag-1 correlation 0.8-0.99 in the campaign's runs), and s² (JᵀJ)⁻¹ then understates the
  // errors. For residuals with lag-1 correlation ρ (an AR(1) process) the variance of a
  // least-squares estimate grows by (1 + ρ)/(1 - ρ): N points weigh as
  // N_eff = N (1 - ρ)/(1 + ρ) independent ones (eq. F1, docs/OBSERVABLES.md), kept within
  // [p + 1, N] (anticorrelated residuals do not earn more than N points).
  {
    const double rMean = r.mean();
    double s0 = 0.0, s1 = 0.0;
    for (Eigen::Index i = 0; i < m; ++i) {
      s0 += (r[i] - rMean) * (r[i] - rMean);
      if (i > 0) s1 += (r[i] - rMean) * (r[i - 1] - rMean);
    }
    fit.residualCorrelation = s0 > 0.0 ? s1 / s0 : 0.0;
    const double rho = std::clamp(fit.residualCorrelation, -0.999, 0.999);
    fit.effectivePoints = std::clamp(static_cast<double>(m) * (1.0 - rho) / (1.0 + rho),
                                     static_cast<double>(np + 1), static_cast<double>(m));
  }
  // The sampling interval Δn: the median spacing of the observations (1 for a series per quake).
  {
    std::vector<double> gaps;
    for (Eigen::Index i = 1; i < m; ++i) gaps.push_back(std::abs(n[i] - n[i - 1]));
    std::nth_element(gaps.begin(), gaps.begin() + gaps.size() / 2, gaps.end());
    fit.sampling = gaps[gaps.size() / 2];
  }
  const double s2 = ssr / static_cast<double>(m - np) *
                    (static_cast<double>(m) / fit.effectivePoints);  // eq. F1
  const Eigen::MatrixXd cov = s2 * (J.transpose() * J).inverse();
  fit.psiInfError = std::sqrt(std::max(0.0, cov(0, 0)));
  fit.tauError = std::sqrt(std::max(0.0, cov(1, 1)));
  if (withOffset) fit.psi0Error = std::sqrt(std::max(0.0, cov(2, 2)));
  fit.correlation = cov(0, 1) / std::sqrt(std::max(1e-300, cov(0, 0) * cov(1, 1)));
  // Is there a rise at all? The model against a constant (the mean), as a likelihood ratio with
  // N_eff points (eq. F3, docs/OBSERVABLES.md): N_eff ln(SSR_const/SSR) above χ²_k at 95 %, k the
  // parameters the model adds (1 for the paper's form, 2 with a free Ψ0). This judges the data, not
  // Ψ∞'s standard error: on a rise that is still straight Ψ∞ and τ are degenerate (only their
  // ratio is fixed), so Ψ∞'s error is huge while the rise itself is plain.
  fit.riseRatio = sst > 0.0 && ssr > 0.0 ? fit.effectivePoints * std::log(sst / ssr)
                                         : (sst > 0.0 ? std::numeric_limits<double>::infinity() : 0.0);
  const double chi2 = withOffset ? 5.99 : 3.84;
  const bool riseSeen = fit.riseRatio > chi2;
  const bool straight = fit.tau > 10.0 * span;  // the data do not bend: no saturation seen
  // Data without a rise drive τ to a boundary (0: a constant; ∞: a straight line), where LM
  // creeps without converging: that is a verdict on the data, not a failure of the fit. A
  // straight line that rises is a rise without its end (unresolved, below).
  const bool atBoundary = fit.tau <= 1.0001 * tauFloor || straight;
  if (!converged && atBoundary && std::isfinite(fit.tau) && !(straight && riseSeen)) {
    fit.status = "no-trend";
    fit.reason = straight ? "tau runs to infinity and the data do not rise (eq. F3)"
                          : "tau runs to 0: the data are a constant";
    return fit;
  }
  if (!(straight && riseSeen) &&
      (!converged || !std::isfinite(fit.psiInf) || !std::isfinite(fit.tau) ||
       !std::isfinite(fit.psiInfError) || !std::isfinite(fit.tauError))) {
    fit.status = "not-converged";
    fit.reason = "Levenberg-Marquardt did not converge in 300 iterations";
    return fit;
  }
  if (!riseSeen) {
    char why[160];
    std::snprintf(why, sizeof why,
                  "no rise: N_eff ln(SSR_const/SSR) = %.2g is under %.2f (eq. F3; N_eff = %.3g)",
                  fit.riseRatio, chi2, fit.effectivePoints);
    fit.status = "no-trend";
    fit.reason = why;
  } else if (fit.tau < 3.0 * fit.sampling) {
    // Two observations fix a step; a third inside the first e-fold is what tests the curve.
    char why[160];
    std::snprintf(why, sizeof why,
                  "tau = %.2g is under 3 observation intervals (%.3g): a step between "
                  "observations, not a resolved rise",
                  fit.tau, fit.sampling);
    fit.status = "step";
    fit.reason = why;
  } else if (straight || !(fit.tauError <= fit.tau)) {
    // A rise, but no bend in it (τ past 10× the span) or a τ its own standard error exceeds: the
    // end is not seen; the profile gives the lower bound the data do support.
    fit.span = span;
    profileInterval(n, y, withOffset, fit, ssr, span);
    char why[200];
    std::snprintf(why, sizeof why,
                  straight ? "the rise is still straight (tau > 10x the %.0f quakes spanned): its "
                             "end is not seen"
                           : "tau's standard error exceeds tau over the %.0f quakes spanned: the "
                             "rise's end is not seen",
                  span);
    fit.status = "unresolved";
    fit.reason = why;
  } else {
    // A rise is there; is its end? Only a series that has seen the plateau determines Ψ∞ (and
    // with it τ): 3 τ is 95 % of the rise. Standard errors at the best fit do not say this,
    // since they assume the model holds out to n → ∞.
    fit.span = span;
    profileInterval(n, y, withOffset, fit, ssr, span);
    // Every τ the data allow must have its plateau in them: 3 τ_high, not 3 τ. An early plateau
    // of a short run fits a τ near span/3 whose interval reaches past it.
    char why[200];
    bool step = false;
    if (std::isinf(fit.tauHigh)) {
      std::snprintf(why, sizeof why, "tau has no upper bound (95 %% profile likelihood)");
    } else if (span < 3.0 * fit.tauHigh) {
      std::snprintf(why, sizeof why,
                    "the series spans %.0f quakes, less than 3 tau_high = %.0f (tau = %.3g, 95 %% "
                    "interval [%.3g, %.3g])",
                    span, 3.0 * fit.tauHigh, fit.tau, fit.tauLow, fit.tauHigh);
    } else if (fit.tauLow < fit.sampling) {
      std::snprintf(why, sizeof why,
                    "tau's 95 %% interval reaches %.2g, below one observation interval (%.3g): "
                    "the data do not tell the rise from a step",
                    fit.tauLow, fit.sampling);
      step = true;
    } else if (fit.psiInf < fit.psi0 - 2.0 * std::hypot(fit.psiInfError, fit.psi0Error) ||
               fit.psiInf > 1.0 + 2.0 * fit.psiInfError) {
      // Ψ ≤ 1 (ψ = ψ_max, eq. 4) and a rise ends above its start; a plateau within 2 standard
      // errors of either bound is the bound seen through the noise, not a violation of it.
      std::snprintf(why, sizeof why,
                    "Psi_inf = %.3g +- %.2g lies outside [Psi_0, 1] = [%.3g, 1] by more than 2 "
                    "standard errors",
                    fit.psiInf, fit.psiInfError, fit.psi0);
    } else {
      why[0] = '\0';
    }
    fit.status = step ? "step" : why[0] ? "unresolved" : "ok";
    fit.reason = why;
  }
  fit.span = span;
  return fit;
}

std::string describeFit(const ExponentialFit& f) {
  char buf[200];
  if (f.ok() && f.withOffset)
    std::snprintf(buf, sizeof buf, "Ψ₀ = %.3f, Ψ∞ = %.3f ± %.3f, τ = %.0f ± %.0f", f.psi0, f.psiInf,
                  f.psiInfError, f.tau, f.tauError);
  else if (f.ok())
    std::snprintf(buf, sizeof buf, "Ψ∞ = %.3f ± %.3f, τ = %.0f ± %.0f", f.psiInf, f.psiInfError,
                  f.tau, f.tauError);
  else if (f.unresolved() && f.tauLow >= 1.0)
    std::snprintf(buf, sizeof buf, "τ ≳ %.0f, Ψ∞ not determined", f.tauLow);
  else if (f.unresolved())
    return "τ and Ψ∞ not determined";
  else
    return "no fit (" + f.status + ": " + f.reason + ")";
  return buf;
}

SlidingLineFit fitSlidingLine(const std::vector<double>& mu, const std::vector<double>& alpha) {
  // Minimise Σ (α_i - 1 + u μ_i)²: u = Σ μ_i (1 - α_i) / Σ μ_i²; var(u) = s² / Σ μ_i².
  SlidingLineFit f;
  double sxy = 0.0, sxx = 0.0;
  const std::size_t m = std::min(mu.size(), alpha.size());
  for (std::size_t i = 0; i < m; ++i) {
    sxy += mu[i] * (1.0 - alpha[i]);
    sxx += mu[i] * mu[i];
  }
  f.points = static_cast<int>(m);
  if (m < 2 || sxx == 0.0 || sxy <= 0.0) return f;
  const double u = sxy / sxx;
  double ssr = 0.0;
  for (std::size_t i = 0; i < m; ++i) ssr += std::pow(alpha[i] - 1.0 + u * mu[i], 2);
  const double uErr = std::sqrt(ssr / static_cast<double>(m - 1) / sxx);
  f.ok = true;
  f.mu0 = 1.0 / u;
  f.mu0Error = uErr / (u * u);  // |dμ0/du| = 1/u²
  return f;
}

}  // namespace rubble::sim
