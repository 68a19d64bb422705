#include "sim/io/number_format.h"

#include <cmath>
#include <cstdio>

namespace rubble::sim {

std::string formatNumber(double v, const char* spec) {
  if (!std::isfinite(v)) return "—";
  char buf[64];
  std::snprintf(buf, sizeof buf, spec, v);
  return buf;
}

std::string formatPlusMinus(double mean, double error, const char* spec) {
  if (!std::isfinite(mean)) return "—";
  if (!(error > 0.0)) return formatNumber(mean, spec);
  return formatNumber(mean, spec) + " ± " + formatNumber(error, "%.2g");
}

}  // namespace rubble::sim
