#pragma once
// The soft-sphere backend: exactly the paper's model (docs/PHYSICS.md), velocity Verlet at dt
// (verlet.h), the pair loop over a Verlet neighbour list (contact_forces.h, sim/neighbor_list.h),
// struct-of-arrays, no allocation inside a step once the buffers have grown. soft.threads parts of
// consecutive grains step in parallel with the same bits as one (contact_forces.h says how); a
// large pile steps chunk by chunk while its list stays valid (blockedStep), with the same bits
// too.

#include <functional>
#include <memory>

#include "sim/backend.h"
#include "sim/backends/soft/contact_forces.h"
#include "sim/backends/soft/contact_law.h"
#include "sim/backends/soft/isa.h"
#include "sim/neighbor_list.h"
#include "sim/worker_pool.h"

namespace rubble::sim::soft {

struct DepartureLaw;

class SoftBackend final : public Backend {
 public:
  explicit SoftBackend(const SceneDef& scene);
  ~SoftBackend() override;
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

  /// Runs the vectorised loops with this instruction set (if the CPU has it; else SSE2). The
  /// default is the widest the CPU has; every choice gives the same bits (tests, benchmarks).
  void useIsa(Isa isa);
  Isa isa() const { return isa_; }
  /// Parts of at least kBlockFrom grains step chunk by chunk of kChunk grains when
  /// the last closing kick saw that no rebuild comes (blockedStep); smaller ones, and any step
  /// that may rebuild, run the four stages one after the other. This sets both numbers
  /// (fromGrains = SIZE_MAX: never blocked); the same bits for any (tests, benchmarks).
  void useBlockedStep(std::size_t fromGrains, std::size_t chunkGrains = kChunk);
  // Measured (docs/PERFORMANCE.md, session 11, squeezed rings): the blocked step is 0.97x as
  // fast as the four stages at 10^4 grains on one thread (their arrays fit the L3), 1.09x at
  // 10^5, 1.29x at 10^6; on two threads 0.91-0.95x at 10^5 (5 10^4 grains a part), 1.28x at 10^6.
  static constexpr std::size_t kBlockFrom = 65536;
  static constexpr std::size_t kChunk = 512;
  /// Steps taken by blockedStep so far (tests).
  std::int64_t blockedSteps() const { return blockedSteps_; }
  /// Runs the portable pair loop of departure_law.h even when no contact-law departure is on
  /// (tests: with every departure at 0 it gives the paper's kernels' bits). A scene with a
  /// contact-law departure always runs it.
  void usePortableLaw(bool on);
  /// Steps in `threads` parts (0 = automatic, resolveThreads); the same bits for any number.
  void useThreads(int threads);
  /// Steps in `parts` parts on `threads` threads (1 <= threads <= parts): useThreads(t) is
  /// useParts(t, t). Several parts on one thread cost what parting costs without a second
  /// core (bench_soft_step's parts:2 threads:1 case); the same bits.
  void useParts(int parts, int threads);
  /// Parts the steps run in.
  int threads() const { return pool_ ? pool_->threads() : 1; }
  /// Bytes the backend holds: its arrays, the neighbour list, the parts' buffers (benchmarks).
  std::size_t memoryBytes() const;
  /// Neighbour-list rebuilds so far (benchmarks, tests).
  std::int64_t listBuilds() const { return list_.builds(); }
  /// Pairs in the neighbour list now (benchmarks).
  std::size_t listedPairs() const { return list_.size(); }

 private:
  /// One part of a step: consecutive grains, their rows of the list, the incoming pairs.
  struct Part {
    PairPart view;                        // what the pair loop sees of it
    std::vector<std::uint32_t> incoming;  // pairs (i, j): i before the part, j in it
    std::vector<double> incomingHistory;  // their ξ at the start of the step [m]
    std::vector<std::uint8_t> incomingTouching;
    ContactScratch scratch;
    ContactTotals totals;                            // this step's statistics of the part's rows
    int stale = 0;                                   // a grain of the part moved past skin/2
    double openSeconds = 0.0;                        // its last (1), when profiling
    double contactSeconds = 0.0, kickSeconds = 0.0;  // its last (3) and (4), when profiling
    // blockedStep: the part's chunks (first row of each, then the part's last row + 1; 1 + the
    // last grain each chunk's rows reach), and the grains other parts read, which it opens
    // before any part starts its chunks: [grainBegin, lowEnd) and [highBegin, grainEnd).
    std::vector<std::size_t> chunkRows, chunkReach;
    std::size_t lowEnd = 0, highBegin = 0;
    int lookStale = 1;  // its last closing kick's look-ahead (closingKickLook)
  };

  /// The pair loop's view of the neighbour list.
  PairArrays pairs();
  /// The pair loop's view of the grain arrays.
  GrainArrays grains(const GrainModel& model, GrainState& state) const;
  /// What attach() and restore() both derive from the grains: radii, kernel, neighbour list,
  /// room for the grain records, the parts.
  void prepare(const GrainModel& model, const GrainState& state);
  /// R_i + R_j and max(1/R_i, 1/R_j) of every listed pair (after each build).
  void pairConstants(const GrainModel& model);
  /// Cuts the grains into parts of about equal work and lists each part's incoming pairs.
  void partition();
  /// Copies the incoming pairs' state before anyone writes it this step.
  void snapshotIncoming(Part& part);
  /// Stage (1) of a step for part p.
  void openPart(int p, const StepInput& in, const GrainModel& model, GrainState& s);
  /// Stages (3) and (4) of a step for part p.
  void closePart(int p, const StepInput& in, const GrainModel& model, GrainState& s);
  /// Stage (4), the closing kick of grains [begin, end), with the damping of eqs. D2 and D7.
  void kickRange(std::size_t begin, std::size_t end, const StepInput& in, const GrainModel& model,
                 GrainState& s);
  /// The pair loop of part p: the paper's kernel_, or departureForces (departure_law.h).
  void pairLoop(Part& part, const PairArrays& view, const GrainArrays& g, double dt);
  /// One step chunk by chunk (the list known to stay valid).
  void blockedStep(const StepInput& in, const GrainModel& model, GrainState& s);
  /// Each part's chunks and borders (Part::chunkRows ...) for the list and the parts as they are.
  void chunkRows();
  /// The opening sweep of grains [begin, end) (none if empty); its stale flag.
  int openRange(std::size_t begin, std::size_t end, const StepInput& in, const GrainModel& model,
                GrainState& s);
  /// The look-ahead closing kick of grains [begin, end); its look-ahead stale flag.
  int closeRangeLooking(std::size_t begin, std::size_t end, double dt, const GrainModel& model,
                        GrainState& s);
  /// job(p) for every part p, on the worker threads (in turn on one).
  void forEachPart(const std::function<void(int)>& job);
  /// Adds the parts' statistics to totals_, in part order.
  void combineTotals();
  /// One part: a step keeps the half-step velocities in the state's own arrays (vx, vy, ω hold
  /// v(t + dt/2) from the opening sweep to the closing kick), not in ux_, uy_, uw_.
  bool inPlace() const { return parts_.size() == 1; }

  ContactParams params_;
  bool attractive_ = false;
  bool trackSliding_ = true;
  double skin_ = 0.3;  // soft.skin: a build's margins are at most half of it [m]
  double dt_ = 5e-4;   // soft.dt [s], for the margins of a build
  /// Each grain's margin for a build from its velocity (vx, vy) [m/s], into margin_.
  const double* margins(const double* vx, const double* vy, std::size_t n);
  bool rotation_ = true;  // some grain has 1/J > 0
  Isa isa_ = bestIsa();
  int threadsWanted_ = 1;  // soft.threads (0 = automatic)
  int partsWanted_ = 0;    // useParts (0: one part per thread)
  /// Makes the pool and the parts that threadsWanted_ and partsWanted_ ask for.
  void configureParts();
  double torqueDamping_ = 0.0;  // departure.torque_damping α (0: the paper's law, never read)
  double forceDamping_ = 0.0;   // departure.force_damping α (likewise)
  std::unique_ptr<DepartureLaw> departureLaw_;  // departure.tangential_damping, rolling_*, ...
  bool portableLaw_ = false;  // run departureForces instead of kernel_ (a contact-law departure)
  ContactKernel kernel_ = nullptr;
  NeighborList list_;
  ContactTotals totals_;
  StepProfile* profile_ = nullptr;    // stage times go here when profiling is on
  std::vector<double> invRadius_;     // 1/R_i [1/m]; length n
  std::vector<double> vpx_, vpy_;     // predicted v(t+dt) for the dashpot [m/s]; length n
  std::vector<double> ux_, uy_, uw_;  // half-step velocities v(t+dt/2) [m/s], ω [rad/s]; n
                                      // (several parts only; empty on one: inPlace())
  std::vector<double> uwr_;           // half-step ω R [m/s]; length n
  std::vector<double> dtq_;           // damped torques of the closing kick (α > 0 only); n
  std::vector<double> dfx_, dfy_;     // damped forces of the closing kick (force damping); n
  std::vector<double> margin_;        // the margins of the next build [m]; n
  std::vector<double> radiusSum_, invRadiusMax_;  // pair constants; length: listed pairs
  std::vector<Part> parts_;                       // one per thread
  std::vector<std::uint32_t> bounds_;             // first grain of each part, then n
  std::unique_ptr<WorkerPool> pool_;              // nullptr for one thread
  // The blocked step (blockedStep) and what the last closing kick saw of the next drift.
  /// Whether a step with `in` on these grains may run blocked, if its list stays valid.
  bool mayBlock(const StepInput& in) const;
  /// Whether the parts are large enough to run blocked (kBlockFrom grains each, useBlockedStep).
  bool partsBlockable() const;
  /// lookKnown_, lookStale_, lookDt_ from the parts' closing kicks of this step.
  void noteLook(const StepInput& in);
  std::size_t blockFrom_ = kBlockFrom, chunk_ = kChunk;  // useBlockedStep
  bool lookKnown_ = false;  // lookStale_ holds the last closing kick's look-ahead
  int lookStale_ = 1;       // a grain will outrun its margin in the next drift by lookDt_
  double lookDt_ = 0.0;
  std::int64_t blockedSteps_ = 0;
};

/// Factory used by the backend table.
std::unique_ptr<Backend> createSoftBackend(const SceneDef& scene);

}  // namespace rubble::sim::soft
