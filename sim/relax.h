#pragma once
// Relaxation of an overlapping initial state before it is integrated. A pile handed to the
// integrator with overlaps of tens of percent stores ½ k_n δ² per contact (≈ 50 J at δ = 0.1 m,
// a thousand times a grain's weight times its size) and explodes; the relaxation removes the
// overlaps quasi-statically instead, leaving the grains at rest (docs/STABILITY.md, hard cases).

#include <cstddef>

#include "sim/grains.h"
#include "sim/scene.h"

namespace rubble::sim {

struct RelaxReport {
  double initialOverlap = 0.0;  ///< worst δ / min(R_i, R_j) before
  double finalOverlap = 0.0;    ///< after
  int iterations = 0;
};

/// Worst overlap δ / min(R_i, R_j) of a state (pairs found with the cell-hash neighbour list).
double worstOverlap(const GrainModel& model, const GrainState& state);

/// Steepest descent on the contact springs alone: each iteration moves every grain by
/// F_i / (2 z_i k_n) (z_i its contacts; the Jacobi step of the linearised springs), capped at a
/// tenth of its radius, until the worst overlap is below `target` or 2000 iterations. Velocities
/// and spins are set to zero: the relaxed pile starts at rest, as the paper's initial state does.
RelaxReport relaxOverlaps(const SceneDef& scene, const GrainModel& model, GrainState& state,
                          double target);

}  // namespace rubble::sim
