cmake_minimum_required(VERSION 3.20)
project(rubble VERSION 0.1.0 LANGUAGES C CXX)

# Layers (DESIGN.md §1): app -> render, sim; render -> sim; sim -> nothing of ours.
# Each layer sees only the include roots of the layers below it (see rubble_expose_headers), so an
# #include "render/..." inside sim/ fails to compile rather than merely being frowned upon.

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

# Determinism (DESIGN.md §8): no FMA contraction, no fast-math; same bits on every x86-64.
add_compile_options(-Wall -Wextra -ffp-contract=off)
set(CMAKE_CXX_FLAGS_RELEASE "-O2 -DNDEBUG")

# rubble_expose_headers_root(<layer>): only creates the include root (for layers whose targets
# live in subdirectories and add it themselves).
function(rubble_expose_headers_root layer)
  set(root "${CMAKE_BINARY_DIR}/include_${layer}")
  file(MAKE_DIRECTORY "${root}")
  if(NOT EXISTS "${root}/${layer}")
    file(CREATE_LINK "${CMAKE_SOURCE_DIR}/${layer}" "${root}/${layer}" SYMBOLIC)
  endif()
endfunction()

# rubble_expose_headers(<target> <layer>): makes "<layer>/..." includable by <target> and its users,
# and nothing else of the source tree.
function(rubble_expose_headers target layer)
  rubble_expose_headers_root(${layer})
  target_include_directories(${target} PUBLIC "${CMAKE_BINARY_DIR}/include_${layer}")
endfunction()

enable_testing()

add_subdirectory(sim)
if(EXISTS "${CMAKE_SOURCE_DIR}/render/CMakeLists.txt")
  add_subdirectory(render)
endif()
add_subdirectory(app)

if(RUBBLE_BUILD_TESTS AND EXISTS "${CMAKE_SOURCE_DIR}/tests/CMakeLists.txt")
  add_subdirectory(tests)
endif()
if(RUBBLE_BUILD_BENCH AND EXISTS "${CMAKE_SOURCE_DIR}/bench/CMakeLists.txt")
  add_subdirectory(bench)
endif()
