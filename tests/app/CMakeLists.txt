# Tests of the `rubble` command: exit codes, messages, files, resume.
rubble_test(app_tests
  SOURCES
    cli_args_test.cpp
    frame_recorder_test.cpp
    run_command_test.cpp
    plot_command_test.cpp
  LIBS rubble_app)
add_dependencies(app_tests rubble)

# --- `rubble compare` and `rubble run --backend box2d` (issue 4)
rubble_test(app_compare_tests
  SOURCES
    compare_table_test.cpp
    compare_command_test.cpp
    run_command_box2d_test.cpp
  LIBS rubble_app)
add_dependencies(app_compare_tests rubble)
# --- end of compare

# `rubble snap` and `rubble movie` (only when the renderer is built).
if(TARGET rubble_render)
  rubble_test(app_picture_tests
    SOURCES
      snap_command_test.cpp
      movie_command_test.cpp
    LIBS rubble_render PkgConfig::RUBBLE_AV
    LABELS render)
  add_dependencies(app_picture_tests rubble)
endif()
