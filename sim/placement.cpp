#include "sim/placement.h"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <utility>
#include <vector>

#include "sim/random.h"

namespace rubble::sim {

void addGrain(GrainModel& model, const SceneDef& scene, double r, bool isLarge) {
  const GrainsDef& g = scene.grains;
  model.add(r, isLarge, g.massScale, g.inertiaScale);
  if (scene.departure.inertiaRule == "reference" && !std::isinf(g.inertiaScale)) {
    const double j = g.inertiaScale * g.massScale / 2.0;  // J_i = J* m* R*^2 / 2, R* = 1 (eq. D8)
    model.inertia.back() = j;
    model.invInertia.back() = 1.0 / j;
  }
}

GrainModel drawGrains(const SceneDef& scene) {
  const GrainsDef& g = scene.grains;
  Rng rng(scene.init.seed);
  std::vector<std::pair<double, bool>> drawn;
  drawn.reserve(static_cast<std::size_t>(scene.grainCount()));
  for (int i = 0; i < g.nLarge; ++i) drawn.emplace_back(rng.uniform(g.largeMin, g.largeMax), true);
  for (int i = 0; i < g.nSmall; ++i) drawn.emplace_back(rng.uniform(g.smallMin, g.smallMax), false);
  for (std::size_t i = drawn.size(); i > 1; --i) std::swap(drawn[i - 1], drawn[rng.below(i)]);
  GrainModel model;
  for (const auto& [r, isLarge] : drawn) addGrain(model, scene, r, isLarge);
  return model;
}

void centreOfMassToOrigin(const GrainModel& model, GrainState& state) {
  double m = 0.0, mx = 0.0, my = 0.0;
  for (std::size_t i = 0; i < model.size(); ++i) {
    m += model.mass[i];
    mx += model.mass[i] * state.x[i];
    my += model.mass[i] * state.y[i];
  }
  const double cx = mx / m, cy = my / m;
  for (std::size_t i = 0; i < model.size(); ++i) {
    state.x[i] -= cx;
    state.y[i] -= cy;
  }
}

GrainState placeOnRings(const SceneDef& scene, const GrainModel& model) {
  const std::size_t n = model.size();
  GrainState state;
  state.resize(n);
  if (n == 0) return state;
  const double gap = scene.init.gap;
  const double rMax = *std::max_element(model.radius.begin(), model.radius.end());
  const double spacing = 2.0 * rMax + gap;  // ring-to-ring: no overlap across rings

  // Ring 0 is the single grain at O; ring k >= 1 has radius k * spacing. Grains fill a ring in
  // index order while the chord to the previous one (and, closing the ring, to the first) leaves
  // `gap`; the slack of each ring is then spread evenly so no ring is lopsided.
  auto step = [&](double ra, double rb, double rho) {
    return 2.0 * std::asin(std::min(1.0, (ra + rb + gap) / (2.0 * rho)));  // chord = ra + rb + gap
  };
  std::size_t next = 1;
  for (int ring = 1; next < n; ++ring) {
    const double rho = ring * spacing;
    const std::size_t first = next;
    double used = 0.0;
    std::size_t end = first + 1;  // a ring always takes at least one grain
    while (end < n) {
      const double add = step(model.radius[end - 1], model.radius[end], rho);
      const double close = step(model.radius[end], model.radius[first], rho);
      if (used + add + close > 2.0 * std::numbers::pi) break;
      used += add;
      ++end;
    }
    const std::size_t count = end - first;
    const double closing = count > 1 ? step(model.radius[end - 1], model.radius[first], rho) : 0.0;
    const double slack = (2.0 * std::numbers::pi - used - closing) / static_cast<double>(count);
    double theta = 0.0;
    for (std::size_t i = first; i < end; ++i) {
      if (i > first) theta += step(model.radius[i - 1], model.radius[i], rho) + slack;
      state.x[i] = rho * std::cos(theta);
      state.y[i] = rho * std::sin(theta);
    }
    next = end;
  }
  Rng rng(scene.init.seed ^ 0x9e3779b97f4a7c15ULL);  // a stream apart from the radii
  for (std::size_t i = 0; i < n; ++i)
    state.angle[i] = rng.uniform(-std::numbers::pi, std::numbers::pi);
  centreOfMassToOrigin(model, state);
  return state;
}

}  // namespace rubble::sim
