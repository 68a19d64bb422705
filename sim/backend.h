#pragma once
// The physics backend interface. The World calls step() once per time step (one virtual call per
// step, never per contact); the backend integrates contacts and the World's central field.

#include <cstdint>
#include <memory>
#include <string>
#include <string_view>
#include <vector>

#include "sim/grains.h"
#include "sim/result.h"
#include "sim/scene.h"
#include "sim/stability.h"
#include "sim/step_profile.h"

namespace rubble::sim {

/// What the World gives a backend for one step from t to t + dt.
struct StepInput {
  double dt = 5e-4;        ///< step [s]
  double fieldEnd = 0.0;   ///< field coefficient c (F = c m r) sampled at t + dt: the mean of
                           ///< -s g/R_ast over [t + dt/2, t + 3dt/2]; for velocity Verlet
  double fieldMean = 0.0;  ///< mean of -s g/R_ast over [t, t + dt]; for first-order schemes
  double drag = 0.0;       ///< β [1/s] of an extra drag F = -β m v on every grain this step
                           ///< (init.collapse_damping in period 0; 0 otherwise)
};

/// One grain-grain contact as the backend sees it now.
struct ContactSample {
  std::uint32_t i = 0, j = 0;  ///< grain indices, i < j
  double fn = 0.0;             ///< normal force magnitude [N], >= 0 unless attractive dashpot
  double ft = 0.0;             ///< tangential force magnitude [N]
  bool sliding = false;        ///< at the Coulomb limit |F_t| = μ f_n
};

/// One touching pair's tangential spring, the history a soft contact carries between steps.
struct ContactHistoryEntry {
  std::uint32_t i = 0, j = 0;  ///< grain indices, i < j
  double xi = 0.0;             ///< tangential displacement ξ [m] along t̂ = (-n_y, n_x)
  bool operator==(const ContactHistoryEntry&) const = default;
};

/// Contact statistics; counters accumulate until resetCounters().
struct ContactTotals {
  std::int64_t contacts = 0;             ///< touching grain pairs now
  std::int64_t sliding = 0;              ///< of which at the Coulomb limit now
  std::int64_t contactSteps = 0;         ///< Σ over steps of touching pairs (since reset)
  std::int64_t slidingSteps = 0;         ///< Σ over steps of sliding pairs (since reset)
  double maxOverlapRatio = 0.0;          ///< max over steps of δ / min(R_i, R_j) (since reset)
  std::uint32_t worstI = 0, worstJ = 0;  ///< the pair that reached maxOverlapRatio
  bool operator==(const ContactTotals&) const = default;
};

class Backend {
 public:
  virtual ~Backend() = default;
  /// Registry name: "soft", "box2d".
  virtual std::string_view name() const = 0;
  /// Takes the grains (after placement or a checkpoint load) and fills state.fx/fy/torque with
  /// the forces at the current positions, field coefficient c included.
  virtual void attach(const GrainModel& model, GrainState& state, double c) = 0;
  /// Advances state from t to t + in.dt. Never throws; the World checks health afterwards.
  virtual void step(const StepInput& in, const GrainModel& model, GrainState& state) = 0;
  /// Contacts touching now (force chains, coordination, α_S at rest).
  virtual void contacts(const GrainModel& model, const GrainState& state,
                        std::vector<ContactSample>& out) const = 0;
  /// Counters since the last resetCounters(), plus the current contact count.
  virtual ContactTotals totals() const = 0;
  /// Restarts the accumulating counters (the World does this at every period end).
  virtual void resetCounters() = 0;
  /// Called by the World when a period opens (right after resetCounters()). A backend whose
  /// own state is more than the GrainState (Box2D's contacts and warm-start impulses) rebuilds
  /// it from the GrainState here, so a run resumed from a period-end checkpoint continues
  /// exactly as the uninterrupted run. Default: nothing.
  virtual void beginPeriod(const GrainModel& model, GrainState& state) {
    (void)model;
    (void)state;
  }
  /// Where to add the stage times of each step (StepProfile's neighbour, contact and integration
  /// fields), or nullptr: then no clock is read. The World sets it (World::setProfiling).
  virtual void setProfile(StepProfile* profile) = 0;
  /// Elastic energy stored in the contacts now [J] (0 for rigid backends).
  virtual double contactEnergy(const GrainModel& model, const GrainState& state) const = 0;
  /// The contact history now (World::save): every touching pair that carries state, in (i, j)
  /// order; empty for a backend that keeps none between steps.
  virtual void saveContacts(std::vector<ContactHistoryEntry>& out) const = 0;
  /// Takes over a saved state (World::restore) without recomputing anything in it: rebuilds what
  /// the backend derives from the grains, then sets the contact history and the counters. The
  /// forces in `state` are kept as saved, since Verlet's next half-kick uses them. Errors: a
  /// history this backend cannot hold (a pair that is not near, or any history for Box2D).
  virtual Status restore(const GrainModel& model, const GrainState& state,
                         const std::vector<ContactHistoryEntry>& contacts,
                         const ContactTotals& counters) = 0;
};

/// One row of the backend table.
struct BackendInfo {
  const char* name;                                           ///< scene value of `backend`
  const char* summary;                                        ///< one line for --help
  std::unique_ptr<Backend> (*create)(const SceneDef& scene);  ///< nullptr if not built
  double (*timeStep)(const SceneDef& scene);                  ///< the step this backend uses
  /// The time-step limits of its integrator for a scene (sim/stability.h); nullptr for a
  /// backend with no stiffness limit (rigid contacts).
  StabilityReport (*stability)(const SceneDef& scene, const GrainModel& model, double rAst);
  const char* missingReason;  ///< why create is nullptr
};

/// The explicit name → factory table (no static self-registration).
const std::vector<BackendInfo>& backendTable();
/// Makes the scene's backend, or says why it cannot (unknown or not built).
Result<std::unique_ptr<Backend>> createBackend(const SceneDef& scene);
/// The table row for a name, or nullptr.
const BackendInfo* findBackend(std::string_view name);

}  // namespace rubble::sim
