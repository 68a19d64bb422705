# ctest -L readers: rubble's export files read by ASE, LAMMPS and ParaView themselves, and
# LAMMPS decks from export-lammps run by lmp and imported back.
add_test(NAME readers.ase_lammps_paraview
  COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/readers_test.sh ${CMAKE_BINARY_DIR}/rubble
          ${CMAKE_BINARY_DIR}/readers_test)
set_tests_properties(readers.ase_lammps_paraview PROPERTIES LABELS readers TIMEOUT 300)
add_test(NAME readers.lammps_deck_import
  COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/lammps_deck_test.sh ${CMAKE_BINARY_DIR}/rubble
          ${CMAKE_BINARY_DIR}/lammps_deck_test)
set_tests_properties(readers.lammps_deck_import PROPERTIES LABELS readers TIMEOUT 300)
