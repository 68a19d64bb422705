# GoogleTest suites mirroring the source tree (tests/sim, tests/render, tests/app).
find_package(GTest REQUIRED)
include(GoogleTest)

# rubble_test(<name> SOURCES <files...> LIBS <targets...> [LABELS <labels...>])
# One executable per suite; every TEST becomes its own ctest entry (gtest_discover_tests).
function(rubble_test name)
  cmake_parse_arguments(T "" "" "SOURCES;LIBS;LABELS" ${ARGN})
  add_executable(${name} ${T_SOURCES})
  target_link_libraries(${name} PRIVATE ${T_LIBS} GTest::gtest GTest::gtest_main)
  get_property(have_box2d GLOBAL PROPERTY RUBBLE_HAVE_BOX2D)
  if(have_box2d)
    set(box2d_flag 1)
  else()
    set(box2d_flag 0)
  endif()
  if(TARGET rubble_render)
    set(render_flag 1)
  else()
    set(render_flag 0)
  endif()
  # Tests that apply only with (or only without) Box2D or the renderer are compiled in or out,
  # never skipped.
  target_compile_definitions(${name} PRIVATE RUBBLE_TEST_HAVE_BOX2D=${box2d_flag}
    RUBBLE_TEST_HAVE_RENDER=${render_flag}
    RUBBLE_SOURCE_DIR="${CMAKE_SOURCE_DIR}" RUBBLE_BINARY_DIR="${CMAKE_BINARY_DIR}")
  set(labels ${T_LABELS})
  if(NOT labels)
    set(labels unit)
  endif()
  # The labels are set once the tests are discovered: passed through gtest_discover_tests's
  # PROPERTIES, "a;b" would become LABELS a and a property named b.
  gtest_discover_tests(${name} DISCOVERY_TIMEOUT 60 TEST_LIST ${name}_TESTS)
  set(label_file "${CMAKE_CURRENT_BINARY_DIR}/${name}_labels.cmake")
  file(WRITE "${label_file}"
    "foreach(t IN LISTS ${name}_TESTS)\n  set_tests_properties(\"\${t}\" PROPERTIES LABELS \"${labels}\")\nendforeach()\n")
  set_property(DIRECTORY APPEND PROPERTY TEST_INCLUDE_FILES "${label_file}")
endfunction()

add_subdirectory(sim)
add_subdirectory(app)
if(TARGET rubble_render)
  add_subdirectory(render)
  add_subdirectory(browser)
endif()

# A real one-node Slurm cluster on this machine (scripts/slurm/cluster.sh): needs root and Debian's
# slurm-wlm and munge (scripts/setup.sh). The tests of this label start and stop their own daemons
# and take the one lock, so two clusters never start at once.
add_subdirectory(slurm)

# Exports opened by the real readers (ASE, LAMMPS, ParaView; scripts/setup.sh installs them).
add_subdirectory(exports)

# `rubble sweep` with a local pool.
add_subdirectory(sweep)

# libFuzzer campaigns, a few seconds per target (label fuzz; the targets build in build/fuzz).
add_subdirectory(fuzz)
