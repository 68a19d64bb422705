#pragma once
// The soft-sphere backend: exactly the paper's model (docs/PHYSICS.md), velocity Verlet at dt
// (verlet.h), the pair kernel over a Verlet neighbour list (contact_forces.h, sim/neighbor_list.h),
// struct-of-arrays, no allocation inside a step.

#include <memory>

#include "sim/backend.h"
#include "sim/backends/soft/contact_forces.h"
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
  void saveContacts(std::vector<ContactHistoryEntry>& out) const override;
  Status restore(const GrainModel& model, const GrainState& state,
                 const std::vector<ContactHistoryEntry>& contacts,
                 const ContactTotals& counters) override;
  void setProfile(StepProfile* profile) override { profile_ = profile; }

  /// Neighbour-list rebuilds so far (benchmarks, tests).
  std::int64_t listBuilds() const { return list_.builds(); }

 private:
  /// The pair kernel's view of the neighbour list.
  PairArrays pairs();
  /// The pair kernel's view of the grain arrays.
  GrainArrays grains(const GrainModel& model, GrainState& state) const;
  /// What attach() and restore() both derive from the grains: radii, kernel, neighbour list.
  void prepare(const GrainModel& model, const GrainState& state);

  ContactParams params_;
  bool attractive_ = false;
  bool trackSliding_ = true;
  double skin_ = 0.3;
  ContactKernel kernel_ = nullptr;
  NeighborList list_;
  ContactTotals totals_;
  StepProfile* profile_ = nullptr;  // stage times go here when profiling is on
  std::vector<double> invRadius_;   // 1/R_i [1/m]; length n
  std::vector<double> vpx_, vpy_;   // predicted v(t+dt) for the dashpot [m/s]; length n
};

/// Factory used by the backend table.
std::unique_ptr<Backend> createSoftBackend(const SceneDef& scene);

}  // namespace rubble::sim::soft
