# ctest -L sweep: `rubble sweep` on this machine (the Slurm side is in tests/slurm).
add_test(NAME sweep.local_pool
  COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/sweep_local_test.sh ${CMAKE_BINARY_DIR}/rubble
          ${CMAKE_BINARY_DIR}/sweep_local_test)
set_tests_properties(sweep.local_pool PROPERTIES LABELS sweep TIMEOUT 300)
add_test(NAME sweep.collect_script
  COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/collect_sweep_test.sh ${CMAKE_BINARY_DIR}/rubble
          ${CMAKE_BINARY_DIR}/collect_sweep_test)
set_tests_properties(sweep.collect_script PROPERTIES LABELS sweep TIMEOUT 60)
