# Tests of the DEM core (sim/).

# --- Backend cross-checks (issue 4): the same test bodies over every backend, and Box2D's own.
rubble_test(sim_backend_tests
  SOURCES
    backend_invariants_test.cpp
    backends/box2d/box2d_backend_test.cpp
  LIBS rubble_sim
  LABELS physics)
# --- end of backend cross-checks
