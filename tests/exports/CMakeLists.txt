# ctest -L readers: rubble's export files read by ASE, LAMMPS and ParaView themselves.
add_test(NAME readers.ase_lammps_paraview
  COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/readers_test.sh ${CMAKE_BINARY_DIR}/rubble
          ${CMAKE_BINARY_DIR}/readers_test)
set_tests_properties(readers.ase_lammps_paraview PROPERTIES LABELS readers TIMEOUT 300)
