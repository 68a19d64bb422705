#include "sim/analysis/lack_of_fit.h"

#include <algorithm>
#include <cmath>
#include <map>

namespace rubble::sim {
namespace {

// The continued fraction of the incomplete beta function, evaluated by the modified Lentz
// method (converges for x < (a + 1)/(a + b + 2)); returns I_x(a, b) up to the prefactor.
double betaFraction(double a, double b, double x) {
  constexpr double kTiny = 1e-300;
  double c = 1.0, d = 1.0 - (a + b) * x / (a + 1.0);
  d = 1.0 / (std::abs(d) < kTiny ? kTiny : d);
  double h = d;
  for (int m = 1; m <= 300; ++m) {
    const double m2 = 2.0 * m;
    // The even and odd coefficients of the fraction, d_{2m} and d_{2m+1}.
    for (const double coef : {m * (b - m) * x / ((a + m2 - 1.0) * (a + m2)),
                              -(a + m) * (a + b + m) * x / ((a + m2) * (a + m2 + 1.0))}) {
      d = 1.0 + coef * d;
      d = 1.0 / (std::abs(d) < kTiny ? kTiny : d);
      c = 1.0 + coef / c;
      if (std::abs(c) < kTiny) c = kTiny;
      h *= c * d;
    }
    if (std::abs(c * d - 1.0) < 1e-14) break;
  }
  return h;
}

// I_x(a, b), the regularised incomplete beta function.
double incompleteBeta(double a, double b, double x) {
  if (x <= 0.0) return 0.0;
  if (x >= 1.0) return 1.0;
  const double lnPrefactor =
      std::lgamma(a + b) - std::lgamma(a) - std::lgamma(b) + a * std::log(x) + b * std::log1p(-x);
  if (x < (a + 1.0) / (a + b + 2.0)) return std::exp(lnPrefactor) * betaFraction(a, b, x) / a;
  return 1.0 -
         std::exp(lnPrefactor) * betaFraction(b, a, 1.0 - x) / b;  // I_x(a,b) = 1 - I_{1-x}(b,a)
}

}  // namespace

double fDistributionUpperTail(double f, double d1, double d2) {
  if (!(f > 0.0)) return 1.0;
  return incompleteBeta(0.5 * d2, 0.5 * d1, d2 / (d2 + d1 * f));
}

LackOfFit lackOfFit(const std::vector<double>& x, const std::vector<double>& y,
                    const std::function<double(double)>& model, int parameters) {
  LackOfFit t;
  std::map<double, std::vector<double>> levels;
  for (std::size_t i = 0; i < std::min(x.size(), y.size()); ++i)
    if (std::isfinite(x[i]) && std::isfinite(y[i])) levels[x[i]].push_back(y[i]);
  double ssPure = 0.0, ssLack = 0.0;
  for (const auto& [xv, ys] : levels) {
    double mean = 0.0;
    for (double v : ys) mean += v;
    mean /= static_cast<double>(ys.size());
    for (double v : ys) ssPure += (v - mean) * (v - mean);
    ssLack += static_cast<double>(ys.size()) * std::pow(mean - model(xv), 2);
    t.points += static_cast<int>(ys.size());
  }
  t.levels = static_cast<int>(levels.size());
  const int dfLack = t.levels - parameters, dfPure = t.points - t.levels;
  if (dfLack < 1 || dfPure < 1 || !(ssPure > 0.0)) return t;
  t.testable = true;
  t.f = (ssLack / dfLack) / (ssPure / dfPure);
  t.pValue = fDistributionUpperTail(t.f, dfLack, dfPure);
  return t;
}

}  // namespace rubble::sim
