# rubble_io: everything that reads or writes files (docs/FORMATS.md): scene TOML, checkpoints,
# trajectories, series.csv, summaries, exports, and the run directory with the run loop.
find_package(tomlplusplus REQUIRED)
add_library(rubble_io STATIC
  analysis_json.cpp
  atomic_file.cpp
  checkpoint.cpp
  export_formats.cpp
  frame_import.cpp
  json_writer.cpp
  lammps_deck.cpp
  process_pool.cpp
  run_import.cpp
  scene_io.cpp
  scene_params.cpp
  series_csv.cpp
  sweep_dir.cpp
  sweep_slurm.cpp
  sweep_spec.cpp
  trajectory.cpp
  vtk_export.cpp
)
rubble_expose_headers(rubble_io sim/io)
target_link_libraries(rubble_io PUBLIC rubble_analysis PRIVATE tomlplusplus::tomlplusplus)
