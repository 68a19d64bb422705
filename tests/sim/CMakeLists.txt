# Tests of the DEM core (sim/). Each suite mirrors one source file or one physical property.
rubble_test(sim_unit_tests
  SOURCES
    io/scene_io_test.cpp
    io/toml_text_test.cpp
    quake_schedule_test.cpp
    io/atomic_file_test.cpp
    io/export_formats_test.cpp
    io/vtk_export_test.cpp
    io/sweep_spec_test.cpp
    io/point_table_test.cpp
    placement_test.cpp
    random_test.cpp
    observables_test.cpp
    contact_restitution_test.cpp
    analysis/angular_modes_test.cpp
    analysis/segregation_fit_test.cpp
    analysis/compare_table_test.cpp
    io/fit_outputs_test.cpp
    io/run_estimate_test.cpp
    analysis/lack_of_fit_test.cpp
    io/series_test.cpp
    snapshot_test.cpp
    io/trajectory_test.cpp
    io/frame_recorder_test.cpp
    neighbor_list_test.cpp
    backends/soft/contact_law_test.cpp
    backends/soft/contact_forces_test.cpp
    step_profile_test.cpp
    worker_pool_test.cpp
  LIBS rubble_io rubble_scenes)

# Physics against analytic values (paper model), and determinism/restart.
rubble_test(sim_physics_tests
  SOURCES
    backends/soft/restitution_test.cpp
    backends/soft/coulomb_test.cpp
    backends/soft/blocked_step_test.cpp
    field_motion_test.cpp
    energy_conservation_test.cpp
    analysis/energy_ledger_test.cpp
    departures_test.cpp
    determinism_test.cpp
    io/checkpoint_test.cpp
    world_state_test.cpp
  LIBS rubble_io rubble_scenes
  LABELS physics)

# Hard cases: stability limits, extreme parameters, pathological initial states.
rubble_test(sim_hard_tests
  SOURCES hard_cases_test.cpp
  LIBS rubble_io rubble_scenes
  LABELS hard)

# Backend cross-checks: the same test bodies over every backend this build has (a backend that is
# not built has no instances: compiled out, never skipped), and Box2D's own mapping and traps
# when it is built.
rubble_test(sim_backend_tests
  SOURCES backend_invariants_test.cpp
  LIBS rubble_io rubble_scenes
  LABELS physics)
get_property(rubble_have_box2d GLOBAL PROPERTY RUBBLE_HAVE_BOX2D)
if(rubble_have_box2d)
  rubble_test(sim_box2d_tests
    SOURCES backends/box2d/box2d_backend_test.cpp
    LIBS rubble_io rubble_scenes
    LABELS physics)
endif()
