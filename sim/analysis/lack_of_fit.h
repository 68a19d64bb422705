#pragma once
// Does a fitted curve describe data with replicates (several seeds at each parameter value)?
// The classical lack-of-fit F test: the scatter of the point means about the curve against the
// scatter of the replicates about their means (pure error). A curve whose misfit is far larger
// than the seeds' own spread is not a description of the data, however small its parameter's
// standard error looks.

#include <functional>
#include <vector>

namespace rubble::sim {

struct LackOfFit {
  bool testable = false;  ///< replicates at some x, and more distinct x than fitted parameters
  int levels = 0;         ///< distinct x values, k
  int points = 0;         ///< data points, N
  double f = 0.0;         ///< F = [SS_lof / (k - p)] / [SS_pe / (N - k)]
  double pValue = 1.0;    ///< P(F' ≥ F) for F' ~ F(k - p, N - k): small = the curve misfits
  /// The curve does not describe the data at the 1 % level.
  bool rejected() const { return testable && pValue < 0.01; }
};

/// The test for `model` (with `parameters` fitted values) on (x_i, y_i); points with equal x
/// (exactly) are replicates.
LackOfFit lackOfFit(const std::vector<double>& x, const std::vector<double>& y,
                    const std::function<double(double)>& model, int parameters);

/// P(X ≥ f) for X ~ F(d1, d2): the regularised incomplete beta I_{d2/(d2 + d1 f)}(d2/2, d1/2).
double fDistributionUpperTail(double f, double d1, double d2);

}  // namespace rubble::sim
