# rubble_app: the `rubble` command: option parsing (CLI11) and calls into the library. Every
# command is a define function in its own file (app/command.h); main.cpp holds the table.
find_package(CLI11 2.1 REQUIRED)

# rubble_steer: a scene key changed on a running world (app/world_change.h), shared by the shell
# and the live viewer.
add_library(rubble_steer STATIC world_change.cpp)
target_include_directories(rubble_steer PUBLIC "${CMAKE_BINARY_DIR}/include_app")
target_link_libraries(rubble_steer PUBLIC rubble_io)

add_library(rubble_app STATIC
  check_command.cpp
  columns_command.cpp
  refit_command.cpp
  command.cpp
  compare_command.cpp
  export_command.cpp
  export_lammps_command.cpp
  import_command.cpp
  keys_command.cpp
  line_editor.cpp
  options.cpp
  plot_command.cpp
  progress.cpp
  report_command.cpp
  run_command.cpp
  shell_command.cpp
  shell_completion.cpp
  shell_session.cpp
  shell_views.cpp
  sweep_command.cpp
  sweep_modes.cpp
)
rubble_expose_headers(rubble_app app)
find_package(PkgConfig REQUIRED)
pkg_check_modules(RUBBLE_READLINE REQUIRED IMPORTED_TARGET readline)  # the shell's prompt
target_link_libraries(rubble_app PUBLIC rubble_io rubble_plot rubble_steer CLI11::CLI11
                      PRIVATE PkgConfig::RUBBLE_READLINE)
target_compile_definitions(rubble_app PUBLIC RUBBLE_VERSION="${PROJECT_VERSION}")
if(TARGET rubble_render)
  add_subdirectory(view)
  target_sources(rubble_app PRIVATE look_options.cpp movie_command.cpp snap_command.cpp
                 view_command.cpp world_movie.cpp)
  target_link_libraries(rubble_app PUBLIC rubble_render rubble_view)
else()
  target_sources(rubble_app PRIVATE render_unavailable.cpp)
endif()

add_executable(rubble main.cpp)
target_link_libraries(rubble PRIVATE rubble_app)
set_target_properties(rubble PROPERTIES RUNTIME_OUTPUT_DIRECTORY "${CMAKE_BINARY_DIR}")
