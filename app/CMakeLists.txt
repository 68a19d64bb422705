# rubble_app: the `rubble` command. Depends on sim (and render when built).
add_library(rubble_app STATIC
  check_command.cpp
  cli_args.cpp
  export_command.cpp
  export_lammps_command.cpp
  import_command.cpp
  compare_command.cpp
  compare_figures.cpp
  compare_table.cpp
  frame_recorder.cpp
  keys_command.cpp
  plot_command.cpp
  progress.cpp
  report_command.cpp
  run_command.cpp
  run_data.cpp
  run_trajectory.cpp
  run_session.cpp
  scene_args.cpp
  shell_command.cpp
  sweep_command.cpp
)
rubble_expose_headers(rubble_app app)
target_link_libraries(rubble_app PUBLIC rubble_io rubble_plot)
target_compile_definitions(rubble_app PUBLIC RUBBLE_VERSION="${PROJECT_VERSION}")
if(TARGET rubble_render)
  target_sources(rubble_app PRIVATE movie_command.cpp picture_options.cpp snap_command.cpp
                                    snap_world.cpp)
  target_link_libraries(rubble_app PUBLIC rubble_render)
else()
  target_sources(rubble_app PRIVATE render_unavailable.cpp)
endif()

add_executable(rubble main.cpp)
target_link_libraries(rubble PRIVATE rubble_app)
set_target_properties(rubble PROPERTIES RUNTIME_OUTPUT_DIRECTORY "${CMAKE_BINARY_DIR}")
