// Microseconds per step of the soft backend on the paper's 1000-grain reference scene, single
// thread: during the initial collapse (many fast contacts forming) and at rest (dense contacts).
// Run: build/bench/bench_soft_step  (bench/run_perf.sh writes docs/PERFORMANCE.md)

#include <benchmark/benchmark.h>

#include <memory>

#include "sim/scene_io.h"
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

}  // namespace

BENCHMARK_MAIN();
