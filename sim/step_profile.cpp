#include "sim/step_profile.h"

#include <cstdio>

namespace rubble::sim {

std::string StepProfile::table() const {
  const double steps1 = steps > 0 ? static_cast<double>(steps) : 1.0;
  const double total = stepSeconds + observeSeconds;
  const double share = total > 0.0 ? 100.0 / total : 0.0;
  std::string out = "stage                               µs/step   share\n";
  char buf[160];
  auto row = [&](const std::string& name, double seconds) {
    std::snprintf(buf, sizeof buf, "%-34s %9.3f %6.1f %%\n", name.c_str(), 1e6 * seconds / steps1,
                  seconds * share);
    out += buf;
  };
  row("neighbour list (" + std::to_string(neighborBuilds) + " builds)", neighborSeconds);
  row("contact forces", contactSeconds);
  row("integration", integrateSeconds);
  row("world (field, health, rest)", worldSeconds());
  row("observation (caller)", observeSeconds);
  row("total over " + std::to_string(steps) + " steps", total);
  return out;
}

}  // namespace rubble::sim
