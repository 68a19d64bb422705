#pragma once
// Observables of a configuration (docs/OBSERVABLES.md, paper §III). Pure functions of model and
// state.

#include "sim/grains.h"

namespace rubble::sim {

/// ψ = <r_large>/<r_all>, distances to O weighted by area R_i^2 (paper eq. 3). 1 when mixed.
double segregationPsi(const GrainModel& model, const GrainState& state);
/// ψ_max = (1 - (1 - α_A)^{3/2}) / α_A for large-grain area fraction α_A (paper §III).
double psiMax(double alphaA);
/// Area fraction of the large grains, α_A = Σ_large R_i^2 / Σ_all R_i^2.
double largeAreaFraction(const GrainModel& model);
/// Ψ = (ψ - 1)/(ψ_max - 1) (paper eq. 4): 0 mixed, 1 fully segregated.
double normalizedPsi(const GrainModel& model, const GrainState& state);

/// Kinetic energy, translational plus rotational [J]: series.csv's `kinetic`.
double kineticEnergy(const GrainModel& model, const GrainState& state);
/// Translational kinetic energy Σ m_i |v_i|² / 2 [J].
double translationalEnergy(const GrainModel& model, const GrainState& state);
/// Rotational kinetic energy Σ J_i ω_i² / 2 [J] (0 for frozen rotation).
double rotationalEnergy(const GrainModel& model, const GrainState& state);
/// Largest grain speed |v_i| [m/s].
double maxSpeed(const GrainState& state);

/// Centre of mass and the kinetic energy of its motion, M |v_cm|^2 / 2.
struct CentreOfMass {
  double x = 0.0, y = 0.0;    ///< position [m]
  double vx = 0.0, vy = 0.0;  ///< velocity [m/s]
  double kinetic = 0.0;       ///< [J]
  double offset() const;      ///< distance from O [m]
};
CentreOfMass centreOfMass(const GrainModel& model, const GrainState& state);

}  // namespace rubble::sim
