#include "sim/segregation_fit.h"

#include <Eigen/Dense>
#include <algorithm>
#include <cmath>

namespace rubble::sim {

double ExponentialFit::at(double n) const { return psiInf * (1.0 - std::exp(-n / tau)); }

namespace {

// Residuals r_i = Ψ_model(n_i) - ψ_i and Jacobian for parameters p = (Ψ∞, τ):
// ∂/∂Ψ∞ = 1 - e^{-n/τ}, ∂/∂τ = -Ψ∞ (n/τ²) e^{-n/τ}.
void evaluate(const Eigen::VectorXd& n, const Eigen::VectorXd& y, const Eigen::Vector2d& p,
              Eigen::VectorXd& r, Eigen::MatrixX2d& J) {
  for (Eigen::Index i = 0; i < n.size(); ++i) {
    const double e = std::exp(-n[i] / p[1]);
    r[i] = p[0] * (1.0 - e) - y[i];
    J(i, 0) = 1.0 - e;
    J(i, 1) = -p[0] * n[i] / (p[1] * p[1]) * e;
  }
}

}  // namespace

ExponentialFit fitSaturatingExponential(const std::vector<double>& nIn, const std::vector<double>& yIn) {
  ExponentialFit fit;
  const Eigen::Index m = static_cast<Eigen::Index>(std::min(nIn.size(), yIn.size()));
  fit.points = static_cast<int>(m);
  if (m < 4) {
    fit.reason = "needs at least 4 points";
    return fit;
  }
  Eigen::VectorXd n(m), y(m);
  for (Eigen::Index i = 0; i < m; ++i) {
    n[i] = nIn[static_cast<std::size_t>(i)];
    y[i] = yIn[static_cast<std::size_t>(i)];
  }
  const double span = n.maxCoeff() - n.minCoeff();
  // Start: Ψ∞ from the last fifth of the data, τ where the data first pass (1 - 1/e) of it.
  const Eigen::Index tail = std::max<Eigen::Index>(1, m / 5);
  Eigen::Vector2d p(y.tail(tail).mean(), std::max(1.0, span / 3.0));
  for (Eigen::Index i = 0; i < m; ++i)
    if (std::abs(y[i]) >= (1.0 - std::exp(-1.0)) * std::abs(p[0]) && n[i] > 0) {
      p[1] = std::max(0.5, n[i]);
      break;
    }
  if (p[0] == 0.0) p[0] = 1e-3;
  const double tauFloor = 1e-3 * std::max(1.0, span);
  Eigen::VectorXd r(m);
  Eigen::MatrixX2d J(m, 2);
  evaluate(n, y, p, r, J);
  double ssr = r.squaredNorm(), lambda = 1e-3;
  bool converged = false;
  for (fit.iterations = 0; fit.iterations < 200; ++fit.iterations) {
    const Eigen::Matrix2d jtj = J.transpose() * J;
    const Eigen::Vector2d g = J.transpose() * r;
    Eigen::Matrix2d a = jtj;
    a.diagonal() += lambda * jtj.diagonal().cwiseMax(1e-12);
    const Eigen::Vector2d step = a.ldlt().solve(-g);
    Eigen::Vector2d trial = p + step;
    trial[1] = std::max(trial[1], tauFloor);  // τ > 0
    Eigen::VectorXd rt(m);
    Eigen::MatrixX2d Jt(m, 2);
    evaluate(n, y, trial, rt, Jt);
    const double ssrTrial = rt.squaredNorm();
    if (ssrTrial < ssr) {
      const double gain = ssr - ssrTrial;
      p = trial;
      r = rt;
      J = Jt;
      ssr = ssrTrial;
      lambda = std::max(lambda / 3.0, 1e-12);
      if (gain <= 1e-12 * (ssr + 1e-30) && step.norm() <= 1e-9 * (p.norm() + 1e-9)) {
        converged = true;
        break;
      }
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
  const double mean = y.mean();
  const double sst = (y.array() - mean).square().sum();
  fit.rmsResidual = std::sqrt(ssr / static_cast<double>(m));
  fit.rSquared = sst > 0 ? 1.0 - ssr / sst : 0.0;
  const double s2 = ssr / static_cast<double>(m - 2);
  const Eigen::Matrix2d cov = s2 * (J.transpose() * J).inverse();
  fit.psiInfError = std::sqrt(std::max(0.0, cov(0, 0)));
  fit.tauError = std::sqrt(std::max(0.0, cov(1, 1)));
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
    fit.reason = "Levenberg-Marquardt did not converge in 200 iterations";
    return fit;
  }
  if (std::abs(fit.psiInf) < 2.0 * fit.psiInfError) {
    fit.status = "no-trend";
    fit.reason = "Psi_inf is within 2 standard errors of 0";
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
