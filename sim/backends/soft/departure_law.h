#pragma once
// Departures from the paper's contact law and integration (sim/scene.h DepartureDef,
// docs/FLYWHEELS.md "Departures", eqs. D3-D5 and D7), for issue 14's search of what removes the
// J* = 10⁴ flywheels. None of this runs for the paper's model: the backend selects the portable
// pair loop below, in one place (SoftBackend::prepare), only when a contact-law departure is on,
// and the damping of the forces only when departure.force_damping > 0; the paper's vectorised
// kernels (contact_forces.cpp) and sweeps (verlet.h) are not touched.
//
// The pair loop is a plain scalar loop over the part's incoming pairs and then its own rows, in
// list order, with the paper's law written as in contact_forces.cpp (the same expressions on
// the same operands, so with every departure at 0 it gives the paper's bits: tested), plus:
//   D3 tangential dashpot: trial F_t = −k_t ξ − γ_t v_t, capped at μ max(f_n, 0); at the cap
//      ξ = −(F_t + γ_t v_t)/k_t (as LAMMPS's linear_history with tangential damping), v_t the
//      contact point's tangential speed from the predicted velocities and the half-step spins
//      (as the normal dashpot's v_n), weighted across a contact's start as the normal dashpot is;
//   D4 rolling resistance: a torque −M on i and +M on j, M = μ_r R_eff max(f_n, 0)
//      clamp((ω_i − ω_j)/ω_c, −1, 1), R_eff = R_i R_j/(R_i + R_j), ω the half-step spins;
//   D5 history reset: ξ = 0 after any step in which the contact is at the Coulomb cap.
// It is portable C++ (no instruction-set variants): a departure run costs 1.9-2.3x the paper's
// per step on the reference pile (docs/PERFORMANCE.md, session 6).

#include <cstddef>

#include "sim/backends/soft/contact_forces.h"
#include "sim/scene.h"

namespace rubble::sim::soft {

/// The contact-law departures of a scene.
struct DepartureLaw {
  double gammaT = 0.0;      ///< tangential dashpot γ_t = x γ [kg/s] (D3); 0 = none
  double muR = 0.0;         ///< rolling-resistance coefficient μ_r (D4); 0 = none
  double omegaC = 1e-3;     ///< ω_c [rad/s], the rolling torque's linear zone (D4)
  bool slideReset = false;  ///< ξ = 0 after a sliding step (D5)
};

/// The scene's contact-law departures (DepartureDef, with γ from ContactDef).
DepartureLaw departureLaw(const SceneDef& scene);

/// The tangential force and new ξ of one contact with the departures D3 and D5 (contact_law.h
/// cundall() when γ_t = 0 and no reset): xi = ξ + v_t dt (the trial history), vDash the
/// tangential speed the dashpot sees [m/s], fn the normal force [N].
Tangential departureTangential(const ContactParams& p, const DepartureLaw& d, double xi,
                               double vDash, double fn);

/// The rolling torque M on grain i of a pair (−M on i, +M on j; D4) [N m]: relSpin = ω_i − ω_j
/// [rad/s], rEff = R_i R_j/(R_i + R_j) [m], fn the normal force [N].
double rollingTorque(const DepartureLaw& d, double relSpin, double rEff, double fn);

/// The portable pair loop over one part with the departures (the ContactKernel contract of
/// contact_forces.h; `attractive` and `rotation` select the normal law and the spins as
/// contactKernel's flags do). The ContactScratch is not needed.
void departureForces(const ContactParams& params, const DepartureLaw& law, bool attractive,
                     bool rotation, const PairArrays& pairs, const PairPart& part,
                     const GrainArrays& grains, double dt, ContactTotals& totals);

/// Local damping of the forces (departure.force_damping, docs/FLYWHEELS.md eq. D7): writes
/// F − α |F| sign v per component to out (in place when out == f), the force a half kick uses
/// instead of F; the translational analogue of dampTorques (verlet.h, eq. D2).
void dampForces(std::size_t n, double alpha, const double* v, const double* f, double* out);

}  // namespace rubble::sim::soft
