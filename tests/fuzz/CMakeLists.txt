# libFuzzer targets (docs/RELIABILITY.md, "Fuzzing"): the scene parser, the checkpoint decoder,
# the trajectory reader and the series reader, each one file of tests/fuzz/.
#
# Two builds meet here. The fuzz build (-DRUBBLE_FUZZ=ON with clang, made by scripts/fuzz.sh in
# build/fuzz) compiles the targets, every rubble library under them instrumented, with
# AddressSanitizer and UndefinedBehaviorSanitizer. The ordinary build registers the ctest
# entries (label fuzz) that have scripts/fuzz.sh build that tree once and run each target for a
# few seconds from seeds made of the presets and of a real run's files.
set(rubble_fuzz_targets scene checkpoint trajectory series)

if(RUBBLE_FUZZ)
  foreach(target ${rubble_fuzz_targets})
    add_executable(${target}_fuzz ${target}_fuzz.cpp)
    target_link_libraries(${target}_fuzz PRIVATE rubble_io)
    target_link_options(${target}_fuzz PRIVATE -fsanitize=fuzzer)
  endforeach()
  return()
endif()

find_program(RUBBLE_CLANGXX NAMES clang++ clang++-14)
if(NOT RUBBLE_CLANGXX)
  message(STATUS "clang++ not found (scripts/setup.sh installs it): no fuzz tests registered")
  return()
endif()
set(seconds $ENV{RUBBLE_FUZZ_SECONDS})
if(NOT seconds)
  set(seconds 15)  # per target in ctest; scripts/fuzz.sh SECONDS runs longer campaigns
endif()
add_test(NAME fuzz.build
  COMMAND env RUBBLE=${CMAKE_BINARY_DIR}/rubble FUZZ_DIR=${CMAKE_BINARY_DIR}/fuzz
          bash ${CMAKE_SOURCE_DIR}/scripts/fuzz.sh --build-only)
set_tests_properties(fuzz.build PROPERTIES LABELS fuzz FIXTURES_SETUP rubble_fuzz_build
                                           TIMEOUT 1200)
# ctest fuzzes from a fixed libFuzzer seed, so that a test run explores the same inputs first on
# every machine and a red CI names a commit, not a draw; scripts/fuzz.sh alone draws a new seed
# each time (longer campaigns find what the fixed one does not).
set(fuzz_seed $ENV{RUBBLE_FUZZ_SEED})
if(NOT fuzz_seed)
  set(fuzz_seed 1)
endif()
foreach(target ${rubble_fuzz_targets})
  add_test(NAME fuzz.${target}
    COMMAND env RUBBLE=${CMAKE_BINARY_DIR}/rubble FUZZ_DIR=${CMAKE_BINARY_DIR}/fuzz
            FUZZ_SEED=${fuzz_seed}
            bash ${CMAKE_SOURCE_DIR}/scripts/fuzz.sh --no-build ${seconds} ${target})
  set_tests_properties(fuzz.${target} PROPERTIES LABELS fuzz FIXTURES_REQUIRED rubble_fuzz_build
                                                 TIMEOUT 600)
endforeach()
