#include "sim/analysis/segregation_fit.h"

#include <Eigen/Dense>
#include <algorithm>
#include <cmath>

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
  const double s2 = ssr / static_cast<double>(m - np);
  const Eigen::MatrixXd cov = s2 * (J.transpose() * J).inverse();
  fit.psiInfError = std::sqrt(std::max(0.0, cov(0, 0)));
  fit.tauError = std::sqrt(std::max(0.0, cov(1, 1)));
  if (withOffset) fit.psi0Error = std::sqrt(std::max(0.0, cov(2, 2)));
  fit.correlation = cov(0, 1) / std::sqrt(std::max(1e-300, cov(0, 0) * cov(1, 1)));
  // Data without a rise drive τ to a boundary (0: a constant; ∞: a straight line), where LM
  // creeps without converging: that is a verdict on the data, not a failure of the fit.
  const bool atBoundary = fit.tau <= 1.0001 * tauFloor || fit.tau > 10.0 * span;
  if (!converged && atBoundary && std::isfinite(fit.tau)) {
    fit.status = "no-trend";
    fit.reason = fit.tau > 10.0 * span ? "tau runs to infinity: no saturation seen"
                                       : "tau runs to 0: the data are a constant";
    return fit;
  }
  if (!converged || !std::isfinite(fit.psiInf) || !std::isfinite(fit.tau) ||
      !std::isfinite(fit.psiInfError) || !std::isfinite(fit.tauError)) {
    fit.status = "not-converged";
    fit.reason = "Levenberg-Marquardt did not converge in 300 iterations";
    return fit;
  }
  if (std::abs(fit.psiInf - fit.psi0) < 2.0 * std::hypot(fit.psiInfError, fit.psi0Error)) {
    fit.status = "no-trend";
    fit.reason = "the rise Psi_inf - Psi_0 is within 2 standard errors of 0";
  } else if (fit.tau < 1.0) {
    fit.status = "no-trend";
    fit.reason = "tau < 1 quake: the data are a constant";
  } else if (fit.tau > 10.0 * span) {
    fit.status = "no-trend";
    fit.reason = "tau > 10x the span of the data: no saturation seen";
  } else if (fit.tauError > fit.tau) {
    fit.status = "no-trend";
    fit.reason = "tau undetermined (standard error > 100 %)";
  } else {
    fit.status = "ok";
  }
  return fit;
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
