# rubble_io: everything that reads or writes files (docs/FORMATS.md): scene TOML, checkpoints,
# trajectories, series.csv, summaries, exports, and the run directory with the run loop.
find_package(tomlplusplus REQUIRED)
find_package(nlohmann_json 3.10 REQUIRED)
add_library(rubble_io STATIC
  atomic_file.cpp
  binary_codec.cpp
  checkpoint.cpp
  compare_files.cpp
  comparison.cpp
  export_formats.cpp
  frame_import.cpp
  frame_plan.cpp
  frame_recorder.cpp
  frame_select.cpp
  json.cpp
  lammps_deck.cpp
  number_format.cpp
  path_status.cpp
  point_table.cpp
  process_pool.cpp
  report_files.cpp
  run_directory.cpp
  run_estimate.cpp
  run_import.cpp
  run_lock.cpp
  run_loop.cpp
  scene_io.cpp
  scene_params.cpp
  series_csv.cpp
  summary.cpp
  sweep_dir.cpp
  sweep_run.cpp
  sweep_slurm.cpp
  sweep_spec.cpp
  toml_text.cpp
  trajectory.cpp
  vtk_export.cpp
)
rubble_expose_headers(rubble_io sim/io)
target_link_libraries(rubble_io PUBLIC rubble_analysis nlohmann_json::nlohmann_json)
if(RUBBLE_FUZZ)
  # toml++ compiled in (its header-only mode), so that the fuzzer's coverage and the sanitizers
  # reach into the TOML parser too, not only into what rubble does with its results.
  target_compile_definitions(rubble_io PRIVATE TOML_HEADER_ONLY=1 RUBBLE_FUZZ_TOML)
else()
  target_link_libraries(rubble_io PRIVATE tomlplusplus::tomlplusplus)
endif()
target_compile_definitions(rubble_io PRIVATE RUBBLE_VERSION="${PROJECT_VERSION}")
