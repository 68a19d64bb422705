# Tests of the `rubble` command: exit codes, messages, files, resume.
rubble_test(app_tests
  SOURCES
    export_command_test.cpp
    run_command_test.cpp
    run_resume_test.cpp
    run_safety_test.cpp
    shell_command_test.cpp
    plot_command_test.cpp
  LIBS rubble_app)
add_dependencies(app_tests rubble)

# `rubble compare` and `rubble run --backend box2d`.
rubble_test(app_compare_tests
  SOURCES
    compare_command_test.cpp
    run_command_box2d_test.cpp
  LIBS rubble_app)
add_dependencies(app_compare_tests rubble)

# `rubble snap` and `rubble movie` (only when the renderer is built).
if(TARGET rubble_render)
  rubble_test(app_picture_tests
    SOURCES
      snap_command_test.cpp
      movie_command_test.cpp
    LIBS rubble_render PkgConfig::RUBBLE_AV
    LABELS render)
  add_dependencies(app_picture_tests rubble)

  # `rubble view`: request parameters, the token, served files; the HTTP server in process.
  rubble_test(app_view_tests
    SOURCES
      view/live_run_test.cpp
      view/view_query_test.cpp
      view/view_server_test.cpp
    LIBS rubble_view
    LABELS render view)
  add_dependencies(app_view_tests rubble)
endif()

# Smoke tests of the analysis examples (examples/*.sh), shrunk to a few quakes.
set(smoke "${CMAKE_BINARY_DIR}/examples_smoke")
foreach(example psi_fit friction_sweep inertia_sweep strength_sweep)
  if(example STREQUAL psi_fit)
    set(out ${smoke}/${example}.png)  # a plot file
  else()
    set(out ${smoke}/${example}.out)  # a report directory
  endif()
  add_test(NAME examples.${example}
    COMMAND env RUBBLE=${CMAKE_BINARY_DIR}/rubble QUAKES=3 "MUS=0.3 0.8" "JS=1 inf" "TS=1.0 1.5"
            RUN=${smoke}/${example} OUT=${out}
            bash ${CMAKE_SOURCE_DIR}/examples/${example}.sh
    WORKING_DIRECTORY ${CMAKE_SOURCE_DIR})
  set_tests_properties(examples.${example} PROPERTIES LABELS examples)
endforeach()
# examples/paper_figure.sh: every committed figure sweep (examples/sweeps/NAME.toml), its whole
# grid at 1 quake and 1 seed, through rubble sweep and rubble report (plot for fig3).
foreach(figure fig3 fig4 fig5_8 fig5_long fig6_7 fig9_10 jstar_scan fig9_10_torque_damping lobe_search)
  add_test(NAME examples.paper_figure_${figure}
    COMMAND env RUBBLE=${CMAKE_BINARY_DIR}/rubble QUAKES=1 SEEDS=1
            RUN=${smoke}/paper_${figure} OUT=${smoke}/paper_${figure}.out
            bash -c "rm -rf '${smoke}/paper_${figure}' && bash examples/paper_figure.sh ${figure}"
    WORKING_DIRECTORY ${CMAKE_SOURCE_DIR})
  set_tests_properties(examples.paper_figure_${figure} PROPERTIES LABELS examples TIMEOUT 900)
endforeach()
# Every committed sweep file (the campaign's and the examples') parses and expands into jobs whose
# scenes are valid: a typo in a key or a value out of range fails here, not hours into a campaign.
file(GLOB sweep_files ${CMAKE_SOURCE_DIR}/examples/sweeps/*.toml)
foreach(sweep_file ${sweep_files})
  get_filename_component(sweep ${sweep_file} NAME_WE)
  add_test(NAME examples.sweep_file_${sweep}
    COMMAND bash -c "rm -rf '${smoke}/dry_${sweep}' && '${CMAKE_BINARY_DIR}/rubble' sweep '${sweep_file}' --out '${smoke}/dry_${sweep}' --dry-run")
  set_tests_properties(examples.sweep_file_${sweep} PROPERTIES LABELS examples)
endforeach()
if(TARGET rubble_render)
  get_property(have_box2d GLOBAL PROPERTY RUBBLE_HAVE_BOX2D)
  if(have_box2d)
    add_test(NAME examples.compare_backends
      COMMAND env RUBBLE=${CMAKE_BINARY_DIR}/rubble QUAKES=1 SEEDS=2
              OUT=${smoke}/compare_backends.out
              bash ${CMAKE_SOURCE_DIR}/examples/compare_backends.sh
      WORKING_DIRECTORY ${CMAKE_SOURCE_DIR})
    set_tests_properties(examples.compare_backends PROPERTIES LABELS examples)
  endif()
endif()

# `rubble shell` on a terminal, typed into through tmux: completion, history, Ctrl-C.
add_test(NAME shell.tmux
  COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/shell_tmux_test.sh $<TARGET_FILE:rubble>
          ${CMAKE_BINARY_DIR}/shell_tmux)
set_tests_properties(shell.tmux PROPERTIES LABELS tmux TIMEOUT 120)

# `rubble view` as started from a terminal: the URL and token, the ssh -L line, the warning off
# loopback, 403 without the token, Ctrl-C.
if(TARGET rubble_render)
  add_test(NAME view.command
    COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/view_command_test.sh $<TARGET_FILE:rubble>
            ${CMAKE_BINARY_DIR}/view_command)
  set_tests_properties(view.command PROPERTIES LABELS view TIMEOUT 120)
endif()

# ctest -L reliability: kill -9 at random moments, resume, compare byte for byte with a straight
# run (scripts/kill_trials.sh; docs/RELIABILITY.md "Kill and resume").
add_test(NAME reliability.kill_trials
  COMMAND env RUBBLE=${CMAKE_BINARY_DIR}/rubble bash ${CMAKE_SOURCE_DIR}/scripts/kill_trials.sh 5 3)
set_tests_properties(reliability.kill_trials PROPERTIES LABELS reliability TIMEOUT 300)
# bench/lobe_map.py: the per-run verdict "lobes beyond chance", departures, rows off O.
add_test(NAME app.lobe_map
  COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/lobe_map_test.sh $<TARGET_FILE:rubble>
          ${CMAKE_BINARY_DIR}/lobe_map_test)
set_tests_properties(app.lobe_map PROPERTIES LABELS app)
