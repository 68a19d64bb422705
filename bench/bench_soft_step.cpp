// Microseconds per step of the soft backend on the paper's 1000-grain reference scene, single
// thread: during the initial collapse (many fast contacts forming) and at rest (dense contacts).
// Run: build/bench/bench_soft_step  (bench/run_perf.sh writes docs/PERFORMANCE.md)

#include <benchmark/benchmark.h>

#include <cmath>
#include <memory>

#include "sim/io/scene_io.h"
#include "sim/world.h"

namespace {

using rubble::sim::World;

std::unique_ptr<World> referenceWorld() {
  auto scene = rubble::sim::loadScene(RUBBLE_SOURCE_DIR "/assets/scenes/reference.toml");
  if (!scene) return nullptr;
  auto world = World::create(*scene);
  return world ? std::move(*world) : nullptr;
}

// Steps 0.5 s .. of the initial collapse: grains falling inwards, contacts forming.
void BM_SoftStepCollapse(benchmark::State& st) {
  auto world = referenceWorld();
  for (int i = 0; i < 1000; ++i) world->step();
  for (auto _ : st) world->step();
  st.counters["contacts"] = static_cast<double>(world->backend().totals().contacts);
}
BENCHMARK(BM_SoftStepCollapse)->Unit(benchmark::kMicrosecond)->Iterations(8000);

// The pile settling after quake 1 (t = 20 s .. 24 s): a dense contact network, ~1200 contacts.
void BM_SoftStepAtRest(benchmark::State& st) {
  auto world = referenceWorld();
  while (world->time() < 20.0) world->step();
  for (auto _ : st) world->step();
  st.counters["contacts"] = static_cast<double>(world->backend().totals().contacts);
}
BENCHMARK(BM_SoftStepAtRest)->Unit(benchmark::kMicrosecond)->Iterations(8000);

// Linear scaling of the neighbour search and the kernels (issue 6): n grains on rings placed
// touching (gap 0) and squeezed by 0.5 %, so that every grain presses on its ring neighbours
// (~2 contacts per grain, overlaps of 1-2 % of a radius) whatever n: the same structure at
// every size. Time per grain-step should not grow with n.
void BM_SoftGrainStep(benchmark::State& st) {
  auto scene = rubble::sim::loadScene(RUBBLE_SOURCE_DIR "/assets/scenes/reference.toml");
  const int n = static_cast<int>(st.range(0));
  scene->grains.nLarge = n / 5;
  scene->grains.nSmall = n - n / 5;
  scene->init.gap = 0.0;
  auto world = std::move(*World::create(*scene));
  for (std::size_t i = 0; i < world->model().size(); ++i) {
    world->mutableState().x[i] *= 0.995;
    world->mutableState().y[i] *= 0.995;
  }
  world->stateChanged();
  for (auto _ : st) world->step();
  st.counters["ns_per_grain_step"] = benchmark::Counter(
      static_cast<double>(st.iterations()) * n * 1e-9,
      benchmark::Counter::kIsRate | benchmark::Counter::kInvert);
  st.counters["contacts_per_grain"] =
      static_cast<double>(world->backend().totals().contacts) / n;
}
BENCHMARK(BM_SoftGrainStep)->Arg(1000)->Arg(100000)->Unit(benchmark::kMicrosecond)->Iterations(200);

}  // namespace

BENCHMARK_MAIN();
