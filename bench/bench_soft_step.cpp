// Microseconds per step of the soft backend on the paper's 1000-grain reference scene, single
// thread: during the initial collapse (many fast contacts forming) and at rest (dense contacts);
// and per grain-step on squeezed rings of growing size. Scenes from tests/scenes (shared with
// the tests). After each timed loop, a further untimed stretch runs with World::setProfiling on
// and reports where the time goes, per stage, as counters (profile_*_us: µs per step).
// Run: build/bench/bench_soft_step; docs/PERFORMANCE.md gives the figures and the machine.

#include <benchmark/benchmark.h>

#include <cmath>
#include <memory>

#include "scenes/piles.h"
#include "sim/world.h"

namespace {

using rubble::sim::StepProfile;
using rubble::sim::World;

std::unique_ptr<World> unwrap(rubble::sim::Result<std::unique_ptr<World>> w, benchmark::State& st) {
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
  world.setProfiling(false);
}

// Steps 1000 .. 9000 of the initial collapse: grains falling inwards, contacts forming.
void BM_SoftStepCollapse(benchmark::State& st) {
  auto world = unwrap(rubble::scenes::referencePile(), st);
  if (!world) return;
  for (int i = 0; i < 1000; ++i) world->step();
  for (auto _ : st) world->step();
  st.counters["contacts"] = static_cast<double>(world->backend().totals().contacts);
  profileCounters(*world, 2000, st);
}
BENCHMARK(BM_SoftStepCollapse)->Unit(benchmark::kMicrosecond)->Iterations(8000);

// The pile settling after quake 1 (t = 20 s .. 24 s): a dense contact network, ~1300 contacts.
void BM_SoftStepAtRest(benchmark::State& st) {
  auto world = unwrap(rubble::scenes::referencePile(), st);
  if (!world) return;
  while (world->time() < 20.0) world->step();
  for (auto _ : st) world->step();
  st.counters["contacts"] = static_cast<double>(world->backend().totals().contacts);
  profileCounters(*world, 2000, st);
}
BENCHMARK(BM_SoftStepAtRest)->Unit(benchmark::kMicrosecond)->Iterations(8000);

// Linear scaling of the neighbour search and the kernels: scenes::squeezedRings(n), the same
// contact structure at every size. Time per grain-step should not grow with n.
void BM_SoftGrainStep(benchmark::State& st) {
  const int n = static_cast<int>(st.range(0));
  auto world = unwrap(rubble::scenes::squeezedRings(n), st);
  if (!world) return;
  for (auto _ : st) world->step();
  st.counters["ns_per_grain_step"] =
      benchmark::Counter(static_cast<double>(st.iterations()) * n * 1e-9,
                         benchmark::Counter::kIsRate | benchmark::Counter::kInvert);
  st.counters["contacts_per_grain"] = static_cast<double>(world->backend().totals().contacts) / n;
}
BENCHMARK(BM_SoftGrainStep)->Arg(1000)->Arg(100000)->Unit(benchmark::kMicrosecond)->Iterations(200);

}  // namespace

BENCHMARK_MAIN();
