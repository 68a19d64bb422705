# rubble_analysis: what a run's numbers say (docs/OBSERVABLES.md): the per-quake series row, the
# Ψ fits, angular modes, statistics over seeds and runs. Pure functions; no files.
find_package(Eigen3 3.3 REQUIRED NO_MODULE)
add_library(rubble_analysis STATIC
  angular_modes.cpp
  energy_ledger.cpp
  compare_table.cpp
  lack_of_fit.cpp
  run_analysis.cpp
  seed_stats.cpp
  segregation_fit.cpp
  series.cpp
  series_recorder.cpp
)
rubble_expose_headers(rubble_analysis sim/analysis)
target_link_libraries(rubble_analysis PUBLIC rubble_sim PRIVATE Eigen3::Eigen)
