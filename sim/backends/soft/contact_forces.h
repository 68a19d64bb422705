#pragma once
// The pair loop of the soft backend: the contact law (contact_law.h) over every listed pair,
// adding each contact's force and torque to both grains. Its inputs are explicit: the pair arrays
// of the neighbour list, the scene's ContactParams, the grain arrays, the step; it updates the
// step's ContactTotals.
//
// Geometry: n = (r_j - r_i)/|r_j - r_i|, t̂ = (-n_y, n_x), overlap δ = R_i + R_j - |r_j - r_i|.
// Normal: approach speed v_n = (v_i - v_j)·n from the predicted velocities v(t+dt) ≈
// v(t+dt/2) + a(t) dt/2 (second-order accurate, where the half-step velocity would lag the
// dashpot by dt/2). Tangential: relative contact-point velocity
// v_t = (v_i - v_j)·t̂ + ω_i R_i + ω_j R_j at the half step, the velocity that moved the grains,
// so ξ += v_t dt is the slip over the step. Forces on i: -f_n n + F_t t̂; on j the opposite;
// torques R_i F_t on i and R_j F_t on j (both signs follow from r × F with levers ±R n).
// Contact start and (attractive law) end are sampled impulse-exactly: see onsetTime().

#include <cstddef>
#include <cstdint>

#include "sim/backend.h"
#include "sim/backends/soft/contact_law.h"

namespace rubble::sim::soft {

/// The pairs the kernel walks: a view of the neighbour list's arrays, each of length count.
struct PairArrays {
  std::size_t count = 0;                  ///< listed pairs (typ. 3 per grain at rest)
  const std::uint32_t* first = nullptr;   ///< grain i of each pair, i < j, sorted by (i, j)
  const std::uint32_t* second = nullptr;  ///< grain j of each pair
  double* history = nullptr;              ///< tangential displacement ξ [m], updated
  std::uint8_t* touching = nullptr;       ///< 1 if the pair overlapped at the last step, updated
};

/// The grain arrays the kernel reads, and the force sums it adds to; each of length n.
struct GrainArrays {
  const double* x = nullptr;          ///< position at t + dt [m]
  const double* y = nullptr;          ///< position at t + dt [m]
  const double* vx = nullptr;         ///< half-step velocity v(t + dt/2) [m/s] (tangential slip)
  const double* vy = nullptr;         ///< half-step velocity v(t + dt/2) [m/s]
  const double* omega = nullptr;      ///< half-step angular velocity [rad/s]
  const double* vpx = nullptr;        ///< predicted velocity v(t + dt) [m/s] (dashpot)
  const double* vpy = nullptr;        ///< predicted velocity v(t + dt) [m/s]
  const double* radius = nullptr;     ///< R_i [m]
  const double* invRadius = nullptr;  ///< 1/R_i [1/m]
  double* fx = nullptr;               ///< force sum [N], added to
  double* fy = nullptr;               ///< force sum [N], added to
  double* torque = nullptr;           ///< torque sum [N m], added to
};

/// One variant of the pair loop. dt [s] = 0 at attach: no slip accumulates and contacts found
/// then count as established. Sets totals.contacts (and .sliding), adds to contactSteps (and
/// slidingSteps), raises maxOverlapRatio with its pair.
using ContactKernel = void (*)(const ContactParams& params, const PairArrays& pairs,
                               const GrainArrays& grains, double dt, ContactTotals& totals);

/// The kernel table, normal law × rotation × sliding bookkeeping, each a template instance so no
/// choice is branched on per contact. rotation = some grain has 1/J > 0; sliding = count sliding
/// pairs for α_S (SoftDef::trackSliding).
ContactKernel contactKernel(bool attractive, bool rotation, bool sliding);

}  // namespace rubble::sim::soft
