#pragma once
// The soft-sphere backend: exactly the paper's model (DESIGN.md §2), velocity Verlet at dt,
// Verlet neighbour lists, struct-of-arrays, no allocation inside a step.

#include <memory>

#include "sim/backend.h"
#include "sim/backends/soft/contact_law.h"
#include "sim/neighbor_list.h"

namespace rubble::sim::soft {

class SoftBackend final : public Backend {
 public:
  explicit SoftBackend(const SceneDef& scene);
  std::string_view name() const override { return "soft"; }
  void attach(const GrainModel& model, GrainState& state, double c) override;
  void step(const StepInput& in, const GrainModel& model, GrainState& state) override;
  void contacts(const GrainModel& model, const GrainState& state,
                std::vector<ContactSample>& out) const override;
  ContactTotals totals() const override { return totals_; }
  void resetCounters() override;
  double contactEnergy(const GrainModel& model, const GrainState& state) const override;
  std::vector<std::uint8_t> saveHistory() const override;
  Status restoreHistory(const std::vector<std::uint8_t>& bytes) override;

  /// Neighbour-list rebuilds so far (benchmarks, tests).
  std::int64_t listBuilds() const { return list_.builds(); }

  /// Which kernel variant the scene selected (one row of the kernel table).
  using ForceKernel = void (*)(SoftBackend&, const GrainModel&, GrainState&, double dt);

 private:
  template <class Normal, bool kRotation, bool kSliding>
  friend void contactForces(SoftBackend&, const GrainModel&, GrainState&, double);
  void computeForces(const GrainModel& model, GrainState& state, double c, double dt);

  ContactParams params_;
  bool attractive_ = false;
  bool trackSliding_ = true;
  double skin_ = 0.3;
  ForceKernel kernel_ = nullptr;
  NeighborList list_;
  ContactTotals totals_;
  std::vector<double> invRadius_;        // 1/R_i [1/m]; length n
  std::vector<double> vpx_, vpy_, vpw_;  // predicted v(t+dt) for the dashpot; length n
};

/// Factory used by the backend table.
std::unique_ptr<Backend> createSoftBackend(const SceneDef& scene);

}  // namespace rubble::sim::soft
