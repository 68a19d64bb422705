#pragma once
// BASELINE, NOT THE SOLVER: a frozen copy of the soft backend as it was before the speed work
// (docs/PERFORMANCE.md, "Against the pre-change solver"): the scalar pair loop over every listed
// pair, the SSE2 Verlet sweeps, the fixed-skin neighbour list, one thread. Compiled only into the
// benchmarks, so that bench_soft_step measures the new solver against the old one side by side
// in one run. It implements the current Backend interface; its algorithm and arithmetic do not
// change, so it gives the solver's bits (bench_soft_step checks the state hashes agree).

#include <memory>

#include "sim/backend.h"

namespace rubble::bench::baseline {

/// The pre-change soft backend for a scene (same scene keys as `soft`).
std::unique_ptr<sim::Backend> makeBaselineSoftBackend(const sim::SceneDef& scene);

}  // namespace rubble::bench::baseline
