#pragma once
// Hand-built piles for render tests: a PileModel and one Snapshot of it.

#include <vector>

#include "sim/snapshot.h"

namespace rubble::render::testing {

/// One grain of a hand-built snapshot.
struct Grain {
  double x, y, r;
  bool large;
  double angle = 0.0;
};

/// A model and one frame of it; passes as the PileFrame that pictures take.
struct TestPile {
  sim::PileModel model;
  sim::Snapshot frame;
  operator sim::PileFrame() const { return {&model, &frame}; }  // NOLINT: implicit by design
};

/// A period-end snapshot of the given grains, named like a real run.
inline TestPile makeSnapshot(const std::vector<Grain>& grains) {
  TestPile p;
  p.model.scene = "reference";
  p.model.backend = "soft";
  p.frame.quake = 500;
  p.frame.stepInPeriod = 25000;
  p.frame.periodEnd = true;
  p.frame.time = 6262.5;
  p.frame.bigPsi = 0.4184;
  for (const Grain& g : grains) {
    p.frame.x.push_back(g.x);
    p.frame.y.push_back(g.y);
    p.model.radius.push_back(g.r);
    p.model.large.push_back(g.large ? 1 : 0);
    p.frame.angle.push_back(g.angle);
  }
  return p;
}

/// The paper's radius populations at their extremes: small 0.4 and 0.6, large 0.8 and 1.2.
inline TestPile paperExtremes() {
  return makeSnapshot(
      {{-3, 0, 0.4, false}, {-1.5, 0, 0.6, false}, {0.5, 0, 0.8, true}, {3, 0, 1.2, true}});
}

}  // namespace rubble::render::testing
