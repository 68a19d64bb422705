#include "sim/observables.h"

#include <algorithm>
#include <cmath>

namespace rubble::sim {

double segregationPsi(const GrainModel& model, const GrainState& state) {
  double wl = 0.0, rl = 0.0, wa = 0.0, ra = 0.0;
  for (std::size_t i = 0; i < model.size(); ++i) {
    const double w = model.radius[i] * model.radius[i];
    const double r = std::hypot(state.x[i], state.y[i]);
    wa += w;
    ra += w * r;
    if (model.large[i]) {
      wl += w;
      rl += w * r;
    }
  }
  if (wl == 0.0 || ra == 0.0) return 1.0;  // no large grains or all at O: nothing to sort
  return (rl / wl) / (ra / wa);
}

double psiMax(double alphaA) { return (1.0 - std::pow(1.0 - alphaA, 1.5)) / alphaA; }

double largeAreaFraction(const GrainModel& model) {
  double wl = 0.0, wa = 0.0;
  for (std::size_t i = 0; i < model.size(); ++i) {
    const double w = model.radius[i] * model.radius[i];
    wa += w;
    if (model.large[i]) wl += w;
  }
  return wl / wa;
}

double normalizedPsi(const GrainModel& model, const GrainState& state) {
  return (segregationPsi(model, state) - 1.0) / (psiMax(largeAreaFraction(model)) - 1.0);
}

double kineticEnergy(const GrainModel& model, const GrainState& state) {
  double e = 0.0;
  for (std::size_t i = 0; i < model.size(); ++i) {
    e += model.mass[i] * (state.vx[i] * state.vx[i] + state.vy[i] * state.vy[i]);
    if (model.invInertia[i] > 0.0) e += model.inertia[i] * state.omega[i] * state.omega[i];
  }
  return 0.5 * e;
}

double translationalEnergy(const GrainModel& model, const GrainState& state) {
  double e = 0.0;
  for (std::size_t i = 0; i < model.size(); ++i)
    e += model.mass[i] * (state.vx[i] * state.vx[i] + state.vy[i] * state.vy[i]);
  return 0.5 * e;
}

double rotationalEnergy(const GrainModel& model, const GrainState& state) {
  double e = 0.0;
  for (std::size_t i = 0; i < model.size(); ++i)
    if (model.invInertia[i] > 0.0) e += model.inertia[i] * state.omega[i] * state.omega[i];
  return 0.5 * e;
}

double maxSpeed(const GrainState& state) {
  double v2 = 0.0;
  for (std::size_t i = 0; i < state.size(); ++i)
    v2 = std::max(v2, state.vx[i] * state.vx[i] + state.vy[i] * state.vy[i]);
  return std::sqrt(v2);
}

double CentreOfMass::offset() const { return std::hypot(x, y); }

CentreOfMass centreOfMass(const GrainModel& model, const GrainState& state) {
  CentreOfMass c;
  double m = 0.0;
  for (std::size_t i = 0; i < model.size(); ++i) {
    m += model.mass[i];
    c.x += model.mass[i] * state.x[i];
    c.y += model.mass[i] * state.y[i];
    c.vx += model.mass[i] * state.vx[i];
    c.vy += model.mass[i] * state.vy[i];
  }
  c.x /= m;
  c.y /= m;
  c.vx /= m;
  c.vy /= m;
  c.kinetic = 0.5 * m * (c.vx * c.vx + c.vy * c.vy);
  return c;
}

}  // namespace rubble::sim
