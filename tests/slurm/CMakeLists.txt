# ctest -L slurm: against a real Slurm started and stopped by each test.
add_test(NAME slurm.cluster_harness
  COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/cluster_test.sh ${CMAKE_BINARY_DIR}/slurm_cluster_test)
set_tests_properties(slurm.cluster_harness PROPERTIES LABELS slurm RESOURCE_LOCK slurm_cluster
  TIMEOUT 300)
add_test(NAME slurm.sweep_array
  COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/sweep_slurm_test.sh ${CMAKE_BINARY_DIR}/rubble
          ${CMAKE_BINARY_DIR}/slurm_sweep_test)
set_tests_properties(slurm.sweep_array PROPERTIES LABELS slurm RESOURCE_LOCK slurm_cluster
  TIMEOUT 300)
