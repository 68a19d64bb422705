#include "sim/quake_schedule.h"

#include <algorithm>
#include <cmath>

namespace rubble::sim {

double QuakeSchedule::sign(double t) const {
  const double n = std::floor(t / period_);
  if (n < 1.0 || duration_ <= 0.0) return 1.0;
  return (t - n * period_) <= duration_ ? -1.0 : 1.0;
}

double QuakeSchedule::meanSign(double t0, double t1) const {
  // ∫ s dt = (t1 - t0) - 2 |[t0, t1] ∩ quakes|.
  double inQuake = 0.0;
  const auto first = static_cast<std::int64_t>(std::max(1.0, std::floor(t0 / period_)));
  const auto last = static_cast<std::int64_t>(std::floor(t1 / period_));
  for (std::int64_t n = first; n <= last; ++n) {
    const double a = std::max(t0, quakeStart(n));
    const double b = std::min(t1, quakeStart(n) + duration_);
    if (b > a) inQuake += b - a;
  }
  return 1.0 - 2.0 * inQuake / (t1 - t0);
}

}  // namespace rubble::sim
