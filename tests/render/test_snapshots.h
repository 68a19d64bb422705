#pragma once
// Hand-built snapshots for render tests.

#include <vector>

#include "sim/snapshot.h"

namespace rubble::render::testing {

/// One grain of a hand-built snapshot.
struct Grain {
  double x, y, r;
  bool large;
  double angle = 0.0;
};

/// A period-end snapshot of the given grains, named like a real run.
inline sim::Snapshot makeSnapshot(const std::vector<Grain>& grains) {
  sim::Snapshot s;
  s.scene = "reference";
  s.backend = "soft";
  s.quake = 500;
  s.stepInPeriod = 25000;
  s.periodEnd = true;
  s.time = 6262.5;
  s.bigPsi = 0.4184;
  for (const Grain& g : grains) {
    s.x.push_back(g.x);
    s.y.push_back(g.y);
    s.radius.push_back(g.r);
    s.large.push_back(g.large ? 1 : 0);
    s.angle.push_back(g.angle);
  }
  return s;
}

/// The paper's radius populations at their extremes: small 0.4 and 0.6, large 0.8 and 1.2.
inline sim::Snapshot paperExtremes() {
  return makeSnapshot(
      {{-3, 0, 0.4, false}, {-1.5, 0, 0.6, false}, {0.5, 0, 0.8, true}, {3, 0, 1.2, true}});
}

}  // namespace rubble::render::testing
