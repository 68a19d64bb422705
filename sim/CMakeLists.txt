# The sim layer, three targets, each seeing only those below it (docs/ARCHITECTURE.md):
#   rubble_sim       the physics core: scene model, World, backends, observables. Knows no file
#                    format, no GL, no render, no app; cannot include sim/io or sim/analysis.
#   rubble_analysis  sim/analysis/: the series of observables, fits, statistics over runs.
#   rubble_io        sim/io/: scene files, checkpoints, trajectories, run directories, the run loop.
add_library(rubble_sim STATIC
  backend_registry.cpp
  contact_restitution.cpp
  grains.cpp
  neighbor_list.cpp
  observables.cpp
  placement.cpp
  quake_schedule.cpp
  relax.cpp
  snapshot.cpp
  stability.cpp
  state_hash.cpp
  step_profile.cpp
  worker_pool.cpp
  world.cpp
  backends/soft/blocked_step.cpp
  backends/soft/contact_forces.cpp
  backends/soft/departure_law.cpp
  backends/soft/isa.cpp
  backends/soft/soft_backend.cpp
  backends/soft/sweeps.cpp
)
rubble_expose_headers(rubble_sim sim EXCLUDE io analysis)
# The stepping hot path at -O3 so its O(n) sweeps vectorise (GCC 12's -O2 cost model refuses
# loops that need an epilogue). Element-wise IEEE operations only: the bits do not change.
# -fno-math-errno and -fno-trapping-math let loops with square roots, divisions and selects
# vectorise (sqrt need not set errno; an operation whose result a select discards may be
# evaluated anyway). -fopenmp-simd honours `#pragma omp simd` (no OpenMP runtime), which the
# sweeps need (verlet.h). Neither changes a value: IEEE results are the same, only errno and the
# exception flags, which rubble never reads, differ. Not -ffast-math, which would.
set_source_files_properties(backends/soft/soft_backend.cpp backends/soft/contact_forces.cpp
  backends/soft/sweeps.cpp backends/soft/blocked_step.cpp neighbor_list.cpp
  PROPERTIES COMPILE_OPTIONS "$<$<CONFIG:Release>:-O3>;-fno-math-errno;-fno-trapping-math;-fopenmp-simd")

if(RUBBLE_WITH_BOX2D)
  find_package(box2d 2.4.1...<3.0 QUIET)  # 2.4.1: per-fixture restitution threshold; 3.x is another API
  if(box2d_FOUND)
    message(STATUS "Box2D ${box2d_VERSION} found: building the box2d backend")
    add_subdirectory(backends/box2d)
  else()
    message(WARNING "Box2D not found (install libbox2d-dev): the box2d backend will report "
                    "itself as not built")
  endif()
endif()

add_subdirectory(analysis)
add_subdirectory(io)
