# Tests of the `rubble` command: exit codes, messages, files, resume.
rubble_test(app_tests
  SOURCES
    cli_args_test.cpp
    run_command_test.cpp
  LIBS rubble_app)
add_dependencies(app_tests rubble)
