cmake_minimum_required(VERSION 3.20)
project(rubble VERSION 0.1.0 LANGUAGES C CXX)

# Layers (docs/ARCHITECTURE.md): app -> render -> sim/io -> sim/analysis -> sim (the physics core).
# Each layer sees only the include roots of the layers below it (see rubble_expose_headers), so an
# #include "render/..." inside sim/, or "sim/io/..." inside the core, fails to compile rather than
# merely being frowned upon.

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

option(RUBBLE_WITH_BOX2D "Build the Box2D cross-check backend (needs libbox2d-dev)" ON)
option(RUBBLE_WITH_RENDER "Build the OSMesa renderer and picture commands" ON)
option(RUBBLE_BUILD_TESTS "Build the GoogleTest suites" ON)
option(RUBBLE_BUILD_BENCH "Build the Google Benchmark programs" ON)
option(RUBBLE_FUZZ "Build only the libFuzzer targets, sanitized (clang; scripts/fuzz.sh)" OFF)

# Determinism (docs/ARCHITECTURE.md, "Rules"): no FMA contraction, no fast-math; same bits on every x86-64.
add_compile_options(-Wall -Wextra -ffp-contract=off)
set(CMAKE_CXX_FLAGS_RELEASE "-O2 -DNDEBUG")

# rubble_expose_headers(<target> <dir> [EXCLUDE <entries...>]): makes "<dir>/..." includable by
# <target> and its users, and nothing else of the source tree. <dir> is a source folder such as
# sim, sim/io or render. EXCLUDE leaves sub-folders of <dir> out of this root (they are exposed by
# their own targets), so e.g. the physics core cannot include sim/io/ or sim/analysis/.
function(rubble_expose_headers target dir)
  cmake_parse_arguments(E "" "" "EXCLUDE" ${ARGN})
  string(REPLACE "/" "_" tag "${dir}")
  if(E_EXCLUDE)
    set(tag "${tag}_core")
  endif()
  set(root "${CMAKE_BINARY_DIR}/include_${tag}")
  set(link "${root}/${dir}")
  if(E_EXCLUDE)
    file(MAKE_DIRECTORY "${link}")
    # CONFIGURE_DEPENDS: a new file in the folder re-runs CMake, which links it.
    file(GLOB entries CONFIGURE_DEPENDS RELATIVE "${CMAKE_SOURCE_DIR}/${dir}"
         "${CMAKE_SOURCE_DIR}/${dir}/*")
    foreach(entry ${entries})
      if(NOT entry IN_LIST E_EXCLUDE AND NOT EXISTS "${link}/${entry}")
        file(CREATE_LINK "${CMAKE_SOURCE_DIR}/${dir}/${entry}" "${link}/${entry}" SYMBOLIC)
      endif()
    endforeach()
  else()
    get_filename_component(parent "${link}" DIRECTORY)
    file(MAKE_DIRECTORY "${parent}")
    if(NOT EXISTS "${link}")
      file(CREATE_LINK "${CMAKE_SOURCE_DIR}/${dir}" "${link}" SYMBOLIC)
    endif()
  endif()
  target_include_directories(${target} PUBLIC "${root}")
endfunction()

enable_testing()

if(RUBBLE_FUZZ)
  # The fuzz build (docs/RELIABILITY.md): the libraries under the targets instrumented for
  # libFuzzer's coverage and checked by ASan and UBSan, asserts on, nothing else built.
  if(NOT CMAKE_CXX_COMPILER_ID STREQUAL "Clang")
    message(FATAL_ERROR "RUBBLE_FUZZ needs clang (-DCMAKE_CXX_COMPILER=clang++)")
  endif()
  set(RUBBLE_WITH_RENDER OFF)
  add_compile_options(-O1 -g -fno-omit-frame-pointer -fsanitize=address,undefined
                      -fno-sanitize-recover=undefined -fsanitize=fuzzer-no-link)
  add_link_options(-fsanitize=address,undefined)
  add_subdirectory(sim)
  add_subdirectory(tests/fuzz)
  return()
endif()

add_subdirectory(sim)
add_subdirectory(render)
add_subdirectory(app)
add_subdirectory(examples)

if(RUBBLE_BUILD_TESTS OR RUBBLE_BUILD_BENCH)
  add_subdirectory(tests/scenes)
endif()
if(RUBBLE_BUILD_TESTS)
  add_subdirectory(tests)
endif()
if(RUBBLE_BUILD_BENCH)
  add_subdirectory(bench)
endif()
