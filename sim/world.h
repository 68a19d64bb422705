#pragma once
// The World: owns the grains, the quake schedule and the backend, and advances them with one
// entry point, step() (cf. b2World_Step). Everything above the core (the run loop, the shell,
// tests, examples) steps a pile only through it.

#include <cstdint>
#include <memory>
#include <string>

#include "sim/backend.h"
#include "sim/grains.h"
#include "sim/quake_schedule.h"
#include "sim/relax.h"
#include "sim/result.h"
#include "sim/scene.h"
#include "sim/step_profile.h"
#include "sim/world_state.h"

namespace rubble::sim {

/// What one call of World::step() did.
enum class StepOutcome {
  Advanced,   ///< integrated one step inside the current period
  PeriodEnd,  ///< reached the end of a period (just before the next quake): record now
  Failed,     ///< health check failed; failure() says why; the state is the one that failed
};

/// Energy budget [J]: translational and rotational kinetic, field potential, contact springs.
struct Energies {
  double translational = 0.0;  ///< Σ m_i |v_i|² / 2
  double rotational = 0.0;     ///< Σ J_i ω_i² / 2 (0 for frozen rotation)
  double field = 0.0;          ///< potential of the central field
  double contact = 0.0;        ///< elastic energy in the contact springs
  /// Translational + rotational: what series.csv calls `kinetic`.
  double kinetic() const { return translational + rotational; }
  double total() const { return translational + rotational + field + contact; }
};

class World {
 public:
  World(const World&) = delete;  // the backend holds pointers into it (profile)
  World& operator=(const World&) = delete;
  /// Builds the scene's grains on rings (paper §II) and its backend.
  static Result<std::unique_ptr<World>> create(const SceneDef& scene);
  /// Uses the given grains instead of the ring placement (tests); computes their forces.
  static Result<std::unique_ptr<World>> create(const SceneDef& scene, GrainModel model,
                                               GrainState state);
  /// The same with a backend that is not in the backend table (a benchmark's baseline); the
  /// time step is the table's for scene.backend.
  static Result<std::unique_ptr<World>> create(const SceneDef& scene, GrainModel model,
                                               GrainState state, std::unique_ptr<Backend> backend);
  /// A world continuing from a saved state (checkpoints, the shell's `set`): restore() of a
  /// world built on `model`. Errors as restore().
  static Result<std::unique_ptr<World>> fromState(const SceneDef& scene, GrainModel model,
                                                  const WorldState& state);

  /// Advances by one step. Phases: (1) at a period boundary, open the next period (reset the
  /// backend's counters, Backend::beginPeriod; with field.centre = com, remove the centre-of-mass
  /// mode, docs/PHYSICS.md); (2) if rest detection is on and the pile is still,
  /// jump to the period end; (3) choose the field coefficient for the step from the quake schedule;
  /// (4) one backend step (then, if the scene departs with departure.spin_drag, the spin drag);
  /// (5) advance the clock; (6) health checks. Never throws.
  StepOutcome step();

  /// Current time t = period * T + stepInPeriod * dt [s].
  double time() const;
  /// Index of the current period: 0 is the initial collapse, n ends just before quake n + 1.
  std::int64_t period() const { return period_; }
  /// Steps taken in the current period.
  std::int64_t stepInPeriod() const { return stepInPeriod_; }
  /// Steps per period; dt() * stepsPerPeriod() == T exactly.
  std::int64_t stepsPerPeriod() const { return stepsPerPeriod_; }
  /// Steps integrated in the current period (fewer than stepsPerPeriod() after a rest skip).
  std::int64_t stepsIntegratedInPeriod() const { return integratedInPeriod_; }
  /// Steps integrated since the start (skipped rest time is not counted).
  std::int64_t stepsTaken() const { return stepsTaken_; }
  /// Step used [s]: the backend's step shortened, if needed, so a period holds whole steps.
  double dt() const { return dt_; }
  /// R_ast [m] used by the field.
  double rAst() const { return rAst_; }
  /// How R_ast was obtained ("scene" or the auto rule with its numbers).
  const std::string& rAstRule() const { return rAstRule_; }
  /// Field coefficient c = -s g / R_ast acting just before t (F = c m r): at a period end,
  /// the normal field, not the quake that starts there.
  double fieldCoefficient(double t) const;

  const SceneDef& scene() const { return scene_; }
  const GrainModel& model() const { return model_; }
  const GrainState& state() const { return state_; }
  /// Mutable state for tests and checkpoint loading; call stateChanged() afterwards.
  GrainState& mutableState() { return state_; }
  /// Re-attaches the backend after the state was edited (recomputes forces).
  void stateChanged();
  /// Relaxes overlaps above init.relax_overlap (sim/relax.h) and re-attaches; a no-op for the
  /// ring placement, which never overlaps. Returns the worst overlap before and after.
  RelaxReport relaxInitialOverlaps();
  Backend& backend() { return *backend_; }
  const Backend& backend() const { return *backend_; }
  const QuakeSchedule& schedule() const { return schedule_; }

  /// Energy budget now.
  Energies energies() const;
  /// Why the last step failed ("" if it did not).
  const std::string& failure() const { return failure_; }
  /// The mutable state now: stepping on from restore(save()) gives the same bits.
  WorldState save() const;
  /// Takes `state` over exactly, forces and contact history included (nothing is recomputed).
  /// Errors: arrays of the wrong length, a clock outside the period, a history the backend
  /// cannot hold; the world is then unchanged.
  Status restore(const WorldState& state);
  /// Sets the clock (tests that start a pile at a given quake; call stateChanged() after).
  void setClock(std::int64_t period, std::int64_t stepInPeriod, std::int64_t stepsTaken);
  /// True once a rest skip ended the current period early.
  bool skippedRest() const { return skippedRest_; }

  /// Turns the per-stage timing of step() on (from zero) or off (profile() keeps what it has);
  /// off by default, and then no clock is read. Profiling never changes the results.
  void setProfiling(bool on);
  bool profiling() const { return profiling_; }
  /// Stage times summed since profiling was turned on (sim/step_profile.h).
  const StepProfile& profile() const { return profile_; }
  /// Adds the caller's observation time between steps (series rows, frames, checkpoints) to
  /// profile().observeSeconds [s]; does nothing while profiling is off.
  void addObserveTime(double seconds) {
    if (profiling_) profile_.observeSeconds += seconds;
  }

 private:
  World(const SceneDef& scene, GrainModel model, GrainState state, std::unique_ptr<Backend> b);
  /// Without attach; backend == nullptr: the table's for scene.backend.
  static Result<std::unique_ptr<World>> build(const SceneDef& scene, GrainModel model,
                                              GrainState state, std::unique_ptr<Backend> backend);
  bool atRest() const;
  /// field.centre = "com": moves the pile so its centre of mass is at O and at rest (world.cpp);
  /// false (failure() says why) if the backend refuses the moved state.
  bool removeCentreOfMassMode();
  /// The field sample velocity Verlet uses at t: c averaged over [t - dt/2, t + dt/2], so the
  /// trapezoid rule integrates the quake's step function exactly.
  double fieldSample(double t) const;
  bool checkHealth();

  SceneDef scene_;
  GrainModel model_;
  GrainState state_;
  std::unique_ptr<Backend> backend_;
  QuakeSchedule schedule_;
  double rAst_ = 1.0;
  std::string rAstRule_;
  double gain_ = 0.0;  // g / R_ast [1/s^2]
  double dt_ = 0.0;
  std::int64_t stepsPerPeriod_ = 0;
  std::int64_t period_ = 0;
  std::int64_t stepInPeriod_ = 0;
  std::int64_t stepsTaken_ = 0;
  std::int64_t integratedInPeriod_ = 0;
  bool skippedRest_ = false;
  double energyAtCheck_ = 0.0;  // mechanical energy at the last energy-growth check
  double scaleAtCheck_ = 0.0;   // kinetic + contact energy then
  bool energyCheckArmed_ = false;
  std::string failure_;
  bool profiling_ = false;
  StepProfile profile_;
};

/// Whole steps per period for a scene: ceil(T / dt) with its backend's dt (World::dt() is T over
/// this, so every quake starts on a step boundary).
std::int64_t stepsPerPeriodOf(const SceneDef& scene);

/// R_ast by the auto rule: the radius of a disk whose area, at packing fraction φ, holds all
/// the grains: π R_ast^2 φ = Σ π R_i^2  ⇒  R_ast = sqrt(Σ R_i^2 / φ).
double autoAsteroidRadius(const GrainModel& model, double packingFraction);

}  // namespace rubble::sim
