// Microseconds per step of the soft backend on the paper's 1000-grain reference scene: during the
// initial collapse (many fast contacts forming) and at rest (dense contacts), the solver beside
// the frozen pre-change solver (bench/baseline, "baseline:1"), in one run; and per grain-step on
// squeezed rings of growing size. Scenes from tests/scenes (shared with the tests). After each
// timed loop of the solver, a further untimed stretch runs with World::setProfiling on and
// reports where the time goes, per stage, as counters (profile_*_us: µs per step).
// Run: build/bench/bench_soft_step [--benchmark_repetitions=5
// --benchmark_enable_random_interleaving=true] docs/PERFORMANCE.md gives the figures, the command
// and the machine.

#include <benchmark/benchmark.h>

#include <cmath>
#include <cstdio>
#include <fstream>
#include <memory>

#include "baseline/soft_baseline.h"
#include "scenes/piles.h"
#include "sim/backends/soft/soft_backend.h"
#include "sim/placement.h"
#include "sim/state_hash.h"
#include "sim/world.h"

namespace {

using rubble::sim::Result;
using rubble::sim::StepProfile;
using rubble::sim::World;

// The reference pile with the solver on `threads` threads (baseline = false) or the pre-change
// copy (true, one thread).
Result<std::unique_ptr<World>> referencePile(bool baseline, int threads = 1) {
  if (!baseline) {
    auto scene = rubble::scenes::referenceScene();
    if (!scene) return scene.error();
    scene->soft.threads = threads;
    return World::create(*scene);
  }
  auto scene = rubble::scenes::referenceScene();
  if (!scene) return scene.error();
  rubble::sim::GrainModel model = rubble::sim::drawGrains(*scene);
  rubble::sim::GrainState state = rubble::sim::placeOnRings(*scene, model);
  return World::create(*scene, std::move(model), std::move(state),
                       rubble::bench::baseline::makeBaselineSoftBackend(*scene));
}

std::unique_ptr<World> unwrap(Result<std::unique_ptr<World>> w, benchmark::State& st) {
  if (!w) {
    st.SkipWithError(w.error().message.c_str());
    return nullptr;
  }
  return std::move(*w);
}

// Steps `steps` more with profiling on and reports each stage in µs per step.
void profileCounters(World& world, int steps, benchmark::State& st) {
  world.setProfiling(true);
  for (int k = 0; k < steps; ++k) world.step();
  const StepProfile& p = world.profile();
  const double per = 1e6 / static_cast<double>(p.steps);
  st.counters["profile_neighbor_us"] = p.neighborSeconds * per;
  st.counters["profile_contact_us"] = p.contactSeconds * per;
  st.counters["profile_integrate_us"] = p.integrateSeconds * per;
  st.counters["profile_world_us"] = p.worldSeconds() * per;
  st.counters["profile_builds_per_1000"] = 1000.0 * static_cast<double>(p.neighborBuilds) / p.steps;
  if (p.partBusySeconds > 0.0) st.counters["profile_part_busy_us"] = p.partBusySeconds * per;
  world.setProfiling(false);
}

// Resident memory of this process [bytes] (Linux /proc/self/statm). Freed memory is not given
// back, so the growth it shows is a lower bound for all but the first and largest world.
double residentBytes() {
  std::ifstream statm("/proc/self/statm");
  double pages = 0.0, resident = 0.0;
  statm >> pages >> resident;
  return resident * 4096.0;
}

// One case of the two below: the reference pile (baseline kernel or the solver on N threads)
// brought to its moment by `warm`, then stepped; the profile only for the solver (the frozen
// baseline has none).
template <class Warm>
void stepReferencePile(benchmark::State& st, Warm warm) {
  const bool baseline = st.range(0) != 0;
  auto world = unwrap(referencePile(baseline, static_cast<int>(st.range(1))), st);
  if (!world) return;
  if (!baseline && st.range(2) != st.range(1))
    dynamic_cast<rubble::sim::soft::SoftBackend&>((*world).backend())
        .useParts(static_cast<int>(st.range(2)), static_cast<int>(st.range(1)));
  warm(*world);
  for (auto _ : st) world->step();
  st.counters["contacts"] = static_cast<double>(world->backend().totals().contacts);
  if (auto* soft = dynamic_cast<rubble::sim::soft::SoftBackend*>(&world->backend()))
    st.counters["listed_pairs"] = static_cast<double>(soft->listedPairs());
  if (!baseline) profileCounters(*world, 2000, st);
}

// baseline 1 thread, solver on 1 and on 2 threads, in one run; and the solver's two parts on one
// thread: what parting costs without a second core (the 2-thread case's part_busy against this
// one's is what running the parts on two cores at once costs, docs/PERFORMANCE.md, session 9).
void baselineAndThreads(benchmark::internal::Benchmark* b) {
  b->ArgNames({"baseline", "threads", "parts"})
      ->Args({1, 1, 1})
      ->Args({0, 1, 1})
      ->Args({0, 2, 2})
      ->Args({0, 1, 2})
      ->Unit(benchmark::kMicrosecond)
      ->UseRealTime()
      ->Iterations(8000);
}

// Steps 1000 .. 9000 of the initial collapse: grains falling inwards, contacts forming.
void BM_SoftStepCollapse(benchmark::State& st) {
  stepReferencePile(st, [](World& w) {
    for (int i = 0; i < 1000; ++i) w.step();
  });
}
BENCHMARK(BM_SoftStepCollapse)->Apply(baselineAndThreads);

// The pile settling after quake 1 (t = 20 s .. 24 s): a dense contact network, ~1300 contacts.
void BM_SoftStepAtRest(benchmark::State& st) {
  stepReferencePile(st, [](World& w) {
    while (w.time() < 20.0) w.step();
  });
}
BENCHMARK(BM_SoftStepAtRest)->Apply(baselineAndThreads);

// Linear scaling of the neighbour search and the kernels: scenes::squeezedRings(n), the same
// contact structure at every size, a static steady state (no implosion). Time per grain-step
// should not grow with n; blocked:1 is the solver as it runs (the blocked step from
// SoftBackend::kBlockFrom grains on), blocked:0 the four stages one after the other at every
// size; bytes_per_grain is the resident memory the world added, per grain; listed_per_grain the
// neighbour list's pairs, timed_builds its rebuilds in the timed steps, and profile_*_us the
// stages of 20 more steps (profiling runs the four stages).
void BM_SoftGrainStep(benchmark::State& st) {
  const int n = static_cast<int>(st.range(0));
  const double before = residentBytes();
  auto world = unwrap(rubble::scenes::squeezedRings(n), st);
  if (!world) return;
  auto& soft = dynamic_cast<rubble::sim::soft::SoftBackend&>(world->backend());
  soft.useThreads(static_cast<int>(st.range(1)));
  if (st.range(2) == 0) soft.useBlockedStep(SIZE_MAX);  // the four stages one after the other
  world->step();
  st.counters["resident_bytes_per_grain"] = (residentBytes() - before) / n;
  const std::int64_t builds = soft.listBuilds();
  for (auto _ : st) world->step();
  st.counters["timed_builds"] = static_cast<double>(soft.listBuilds() - builds);
  st.counters["ns_per_grain_step"] =
      benchmark::Counter(static_cast<double>(st.iterations()) * n * 1e-9,
                         benchmark::Counter::kIsRate | benchmark::Counter::kInvert);
  st.counters["contacts_per_grain"] = static_cast<double>(world->backend().totals().contacts) / n;
  st.counters["listed_per_grain"] = static_cast<double>(soft.listedPairs()) / n;
  st.counters["held_bytes_per_grain"] =
      static_cast<double>(rubble::sim::memoryBytes(world->model(), world->state()) +
                          soft.memoryBytes()) /
      n;
  profileCounters(*world, 20, st);  // where the time goes at this size (µs per step)
}
void grainStepArgs(benchmark::internal::Benchmark* b) {
  b->ArgNames({"n", "threads", "blocked"});
  for (int blocked : {1, 0})  // 0: the four stages in turn
    for (int threads : {1, 2})
      for (int n : {1000, 10000, 100000, 1000000}) b->Args({n, threads, blocked});
}
// A fixed number of steps: the rings start to fall in the field, so a longer run would time
// another structure.
BENCHMARK(BM_SoftGrainStep)
    ->Apply(grainStepArgs)
    ->Unit(benchmark::kMicrosecond)
    ->UseRealTime()
    ->Iterations(100);

// The baseline must be the same computation: both step the reference pile through its collapse
// and quake 1 to the same bits, or the comparison means nothing.
bool baselineAgrees() {
  auto now = referencePile(false), before = referencePile(true);
  if (!now || !before) return false;
  while ((*now)->time() < 14.0) {
    (*now)->step();
    (*before)->step();
  }
  const bool same =
      rubble::sim::stateHash((*now)->state()) == rubble::sim::stateHash((*before)->state());
  std::printf("baseline and solver after %lld steps: %s\n",
              static_cast<long long>((*now)->stepsTaken()), same ? "the same bits" : "DIFFERENT");
  return same;
}

}  // namespace

int main(int argc, char** argv) {
  benchmark::Initialize(&argc, argv);
  if (benchmark::ReportUnrecognizedArguments(argc, argv)) return 1;
  if (!baselineAgrees()) return 1;
  benchmark::RunSpecifiedBenchmarks();
  benchmark::Shutdown();
  return 0;
}
