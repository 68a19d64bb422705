// Instructions per step of the soft solver and of the frozen pre-change solver (bench/baseline),
// counted by callgrind: a measure that, unlike wall time, does not depend on what else runs on
// the machine. Each phase steps the reference pile to its start untimed, then steps `steps` more
// inside a function of its own, which callgrind counts alone:
//   valgrind --tool=callgrind --collect-atstart=no --toggle-collect='*measure*'
//            build/bench/step_instructions [steps]
//   callgrind_annotate --inclusive=yes callgrind.out.<pid> | grep measure
// measureRest* covers t = 20 s onwards (the dense pile after quake 1), measureCollapse* steps
// 1000 onwards of the initial collapse.

#include <cstdio>
#include <cstdlib>
#include <memory>

#include "baseline/soft_baseline.h"
#include "scenes/piles.h"
#include "sim/placement.h"
#include "sim/state_hash.h"
#include "sim/world.h"

namespace {

using rubble::sim::World;

std::unique_ptr<World> pile(bool baseline) {
  auto scene = rubble::scenes::referenceScene();
  if (!scene) {
    std::fprintf(stderr, "%s\n", scene.error().message.c_str());
    std::exit(1);
  }
  rubble::sim::GrainModel model = rubble::sim::drawGrains(*scene);
  rubble::sim::GrainState state = rubble::sim::placeOnRings(*scene, model);
  auto w = baseline ? World::create(*scene, std::move(model), std::move(state),
                                    rubble::bench::baseline::makeBaselineSoftBackend(*scene))
                    : World::create(*scene, std::move(model), std::move(state));
  if (!w) {
    std::fprintf(stderr, "%s\n", w.error().message.c_str());
    std::exit(1);
  }
  return std::move(*w);
}

void steps(World& w, int n) {
  for (int k = 0; k < n; ++k) w.step();
}

[[gnu::noinline]] void measureCollapseBaseline(World& w, int n) { steps(w, n); }
[[gnu::noinline]] void measureCollapseSolver(World& w, int n) { steps(w, n); }
[[gnu::noinline]] void measureRestBaseline(World& w, int n) { steps(w, n); }
[[gnu::noinline]] void measureRestSolver(World& w, int n) { steps(w, n); }

}  // namespace

int main(int argc, char** argv) {
  const int n = argc > 1 ? std::atoi(argv[1]) : 2000;
  for (bool baseline : {true, false}) {
    auto w = pile(baseline);
    steps(*w, 1000);
    (baseline ? measureCollapseBaseline : measureCollapseSolver)(*w, n);
    const std::uint64_t collapse = rubble::sim::stateHash(w->state());
    while (w->time() < 20.0) w->step();
    (baseline ? measureRestBaseline : measureRestSolver)(*w, n);
    std::printf("%s: state hash after the collapse phase %016llx, after the rest phase %016llx\n",
                baseline ? "baseline" : "solver  ", static_cast<unsigned long long>(collapse),
                static_cast<unsigned long long>(rubble::sim::stateHash(w->state())));
  }
  return 0;
}
