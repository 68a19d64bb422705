#pragma once
// The central field of paper eq. (1), F_i = -s(t) m_i g r_i / R_ast, written as F_i = c m_i r_i
// with c = -s g / R_ast. The World chooses c for each step (sim/world.cpp); every backend adds it
// with this one kernel, so all backends feel identical external forces.

#include "sim/grains.h"

namespace rubble::sim {

/// The field force component c m x on one grain (paper eq. 1); every kernel below and every
/// backend's fused loop goes through this one expression.
inline double centralFieldForce(double c, double mass, double coordinate) {
  return c * mass * coordinate;
}

/// Adds c m_i r_i to the force of every grain (c [1/s^2]: -g/R_ast at rest, +g/R_ast in a quake).
inline void addCentralField(const GrainModel& model, GrainState& state, double c) {
  const std::size_t n = model.size();
  const double* m = model.mass.data();
  const double* x = state.x.data();
  const double* y = state.y.data();
  double* fx = state.fx.data();
  double* fy = state.fy.data();
  for (std::size_t i = 0; i < n; ++i) {
    fx[i] += centralFieldForce(c, m[i], x[i]);
    fy[i] += centralFieldForce(c, m[i], y[i]);
  }
}

/// Potential energy of the field, U = -c/2 Σ m_i r_i^2 [J] (F = -∇U with F = c m r).
inline double centralFieldEnergy(const GrainModel& model, const GrainState& state, double c) {
  double sum = 0.0;
  for (std::size_t i = 0; i < model.size(); ++i)
    sum += model.mass[i] * (state.x[i] * state.x[i] + state.y[i] * state.y[i]);
  return -0.5 * c * sum;
}

}  // namespace rubble::sim
