#include "sim/analysis/seed_stats.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace rubble::sim {
namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

}  // namespace

double SeedStats::standardError() const {
  return n >= 2 ? sd / std::sqrt(static_cast<double>(n)) : 0.0;
}

SeedStats seedStats(const std::vector<double>& values) {
  SeedStats s;
  s.values = values;
  double sum = 0.0;
  s.min = std::numeric_limits<double>::infinity();
  s.max = -std::numeric_limits<double>::infinity();
  for (double v : values) {
    if (!std::isfinite(v)) continue;
    ++s.n;
    sum += v;
    s.min = std::min(s.min, v);
    s.max = std::max(s.max, v);
  }
  if (s.n == 0) {
    s.mean = s.min = s.max = kNaN;
    return s;
  }
  s.mean = sum / s.n;
  if (s.n > 1) {
    double ss = 0.0;
    for (double v : values)
      if (std::isfinite(v)) ss += (v - s.mean) * (v - s.mean);
    s.sd = std::sqrt(ss / (s.n - 1));
  }
  return s;
}

Difference difference(const SeedStats& a, const SeedStats& b) {
  std::vector<double> d;
  for (std::size_t k = 0; k < a.values.size() && k < b.values.size(); ++k)
    if (std::isfinite(a.values[k]) && std::isfinite(b.values[k]))
      d.push_back(b.values[k] - a.values[k]);
  const SeedStats s = seedStats(d);
  Difference out;
  out.delta = s.mean;
  out.sd = s.sd;
  out.n = s.n;
  out.z = (s.n >= 2 && s.sd > 0.0) ? s.mean / (s.sd / std::sqrt(static_cast<double>(s.n))) : kNaN;
  return out;
}

}  // namespace rubble::sim
