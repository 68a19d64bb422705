#pragma once
// The energy ledger of a soft-backend pile (docs/ENERGY_LEDGER.md): the mechanical energy at every
// step — translation, rotation, the central field, the normal and tangential springs — and what
// the contact laws dissipated since the ledger started — the normal law beyond its spring
// (dashpot and the never-attractive clamp), Coulomb sliding, the tangential springs of contacts
// that parted — plus the work the quakes did by switching the field. With every term right,
// E(now) + dissipated − quake work = E(start) up to velocity Verlet's integration error.
//
// Built outside the contact kernel, from public state only: the World's GrainState (positions,
// velocities, forces and torques, from which the half-step and predicted velocities the kernel
// used follow exactly), the backend's saved contact history ξ (Backend::saveContacts), the scene's
// contact law (sim/backends/soft/contact_law.h) and the quake schedule. Call record() after every
// World::step(); a skipped step (rest skip, restored state) is refused by start() again.

#include <cstdint>
#include <vector>

#include "sim/world.h"

namespace rubble::sim {

/// Mechanical energy of the pile at one step [J].
struct LedgerEnergy {
  double translational = 0.0;     ///< Σ m |v|²/2
  double rotational = 0.0;        ///< Σ J ω²/2 over grains with finite J
  double field = 0.0;             ///< -c/2 Σ m r², c the field coefficient the step used
  double normalSpring = 0.0;      ///< Σ k_n δ²/2 over touching pairs
  double tangentialSpring = 0.0;  ///< Σ k_t ξ²/2 over touching pairs
  /// The sum of the five terms.
  double total() const {
    return translational + rotational + field + normalSpring + tangentialSpring;
  }
};

/// Energy flows accumulated since the ledger started [J].
struct LedgerFlows {
  double normal = 0.0;   ///< dissipated by the normal law beyond its spring, ∫ (f_n - k_n δ) dδ
  double sliding = 0.0;  ///< dissipated by Coulomb sliding, Σ k_t ξ̄ × (plastic slip)
  double parting = 0.0;  ///< k_t ξ²/2 of tangential springs dropped when their contact ended
  double quake = 0.0;    ///< work done on the pile by the field's switches (quake edges)
  double rotation = 0.0;  ///< work of the contact torques on rotation, Σ τ̄ Δθ (energy moved
                          ///< into spin; part of the energy, not a loss)
  /// Everything the laws dissipated: normal + sliding + parting.
  double dissipated() const { return normal + sliding + parting; }
};

/// Spin of the pile at one step.
struct LedgerSpin {
  double spin = 0.0;         ///< Σ J ω over grains with finite J [kg m²/s]
  double absSpin = 0.0;      ///< Σ J |ω| [kg m²/s]: the flywheel reservoir, whatever the signs
  double orbital = 0.0;      ///< Σ m (x v_y - y v_x) about O [kg m²/s]
  double brakeTorque = 0.0;  ///< Σ over touching pairs of μ f_n (R_i + R_j) [N m]: the torque
                             ///< that would brake every spin if every contact slid against it
  double spinSlip2 = 0.0;  ///< Σ over touching pairs of (ω_i R_i + ω_j R_j)² [m²/s²]: the slip
                           ///< the spins alone make at the contacts
  double spinSpeed2 = 0.0;    ///< Σ over touching pairs of (ω_i R_i)² + (ω_j R_j)² [m²/s²]
  std::int64_t contacts = 0;  ///< touching pairs
  std::int64_t sliding = 0;   ///< of which at the Coulomb limit (|k_t ξ| = μ f_n)
  /// Flywheel spin-down time Σ J|ω| / Σ μ f_n (R_i + R_j) [s] (docs/ENERGY_LEDGER.md); +inf
  /// when nothing brakes.
  double flywheelTime() const;
  /// spinSlip2 / spinSpeed2: 1 when neighbours' spins are unrelated, 0 when every pair turns like
  /// meshed gears (ω_i R_i = -ω_j R_j, no slip), 2 when neighbours turn together; nan without spin.
  double gearing() const;
};

class EnergyLedger {
 public:
  /// Starts the ledger at the world's current step (forces in its state must be current: after
  /// a step, World::create or stateChanged). The world's backend must be "soft".
  explicit EnergyLedger(const World& world);
  /// Restarts the ledger at the world's current step: flows to zero, start() = now().
  void restart(const World& world);
  /// Books the step the world just took (exactly one World::step() since the last call).
  void record(const World& world);

  /// Energy when the ledger (re)started.
  const LedgerEnergy& start() const { return start_; }
  /// Energy at the last recorded step.
  const LedgerEnergy& now() const { return now_; }
  /// Flows since the ledger (re)started.
  const LedgerFlows& flows() const { return flows_; }
  /// Spin at the last recorded step.
  const LedgerSpin& spin() const { return spin_; }
  /// E(now) + dissipated - quake work - E(start) [J]: integration error only.
  double closure() const;
  /// Velocity Verlet's kinetic offset dt²/8 Σ (|F|²/m + τ²/J) now [J]: the kinetic energy minus
  /// the quantity the scheme's work identity conserves exactly (docs/ENERGY_LEDGER.md).
  double verletOffset() const { return offsetNow_; }
  /// The same offset at the start [J].
  double verletOffsetStart() const { return offsetStart_; }
  /// The bound on |closure()| derived in docs/ENERGY_LEDGER.md:
  /// (ω dt)²/4 × (largest moving energy since the start + dissipated) + both Verlet offsets, with
  /// ω the stiffest pair mode of the pile (omegaMax()). Second order in dt.
  double bound() const;
  /// ω of the stiffest two-grain mode [rad/s]: the larger of √(2 k_n/m) and
  /// √(k_t (2/m + 2 R²/J)) for the lightest grain (docs/STABILITY.md).
  double omegaMax() const { return omegaMax_; }
  /// Largest translational + rotational + spring energy seen since the start [J].
  double movingMax() const { return movingMax_; }
  /// Steps recorded since the start.
  std::int64_t steps() const { return steps_; }

 private:
  struct Pair {  ///< one touching pair at the last recorded step
    std::uint32_t i = 0, j = 0;
    double delta = 0.0;  ///< overlap δ [m]
    double fn = 0.0;     ///< the normal force the kernel applied [N]
    double xi = 0.0;     ///< tangential displacement ξ after the step [m]
  };
  void measure(const World& world, bool first);
  void noteMoving();

  double kn_ = 0.0, gamma_ = 0.0, kt_ = 0.0, mu_ = 0.0;
  bool attractive_ = false;
  LedgerEnergy start_, now_;
  LedgerFlows flows_;
  LedgerSpin spin_;
  double offsetStart_ = 0.0, offsetNow_ = 0.0;
  double omegaMax_ = 0.0, dt_ = 0.0, movingMax_ = 0.0;
  std::int64_t steps_ = 0;
  std::int64_t stepsTaken_ = 0;  // the world's step count at the last record
  double c_ = 0.0;               // field coefficient of the last recorded step
  GrainState prev_;              // the state at the last recorded step
  std::vector<Pair> pairs_, next_;
  std::vector<ContactHistoryEntry> history_;
};

/// The field coefficient c [1/s²] the World gave the backend for the force at time t (F = c m r):
/// -s g/R_ast averaged over [t - dt/2, t + dt/2] (docs/PHYSICS.md, "Quake edges").
double stepFieldCoefficient(const World& world, double t);

}  // namespace rubble::sim
