#pragma once
// Statistics over the seeds of one setting (docs/OBSERVABLES.md): mean, sample standard deviation,
// range; and the paired difference of two settings run from the same initial grains of each seed.

#include <vector>

namespace rubble::sim {

/// Mean and spread of one quantity over seeds (NaN values are left out).
struct SeedStats {
  std::vector<double> values;   ///< per seed, in seed order (NaN where not available)
  int n = 0;                    ///< finite values
  double mean = 0.0;            ///< NaN when n == 0
  double sd = 0.0;              ///< sample standard deviation (n - 1); 0 when n < 2
  double min = 0.0, max = 0.0;  ///< range of the finite values
  /// Standard error of the mean, sd / √n (0 when n < 2: undetermined, not zero).
  double standardError() const;
};
/// Statistics of per-seed values.
SeedStats seedStats(const std::vector<double>& values);

/// Paired difference of another setting from a reference: both run from the same initial
/// grains of each seed, so per seed d_s = other_s - reference_s, and over the seeds with both
/// values Δ = mean d_s, sd of d_s, and z = Δ / (sd / √n), the paired t statistic (NaN when
/// n < 2 or sd = 0).
struct Difference {
  double delta = 0.0;  ///< mean paired difference (NaN with no pair)
  double sd = 0.0;     ///< sample sd of the paired differences
  int n = 0;           ///< seeds with both values
  double z = 0.0;      ///< Δ / (sd/√n)
};
Difference difference(const SeedStats& reference, const SeedStats& other);

}  // namespace rubble::sim
