# rubble_scenes: scenes written once as plain creation functions and shared by the tests, the
# benchmarks and the examples (the idea of Box2D's shared/ library). It lives under tests/
# because its first users are tests and each scene's pinned determinism hash is checked there
# (tests/sim/determinism_test.cpp); it needs no GoogleTest, so bench/ links it too. Added by the
# top-level CMakeLists.txt whenever tests or benchmarks are built.
add_library(rubble_scenes STATIC piles.cpp two_grains.cpp)
target_link_libraries(rubble_scenes PUBLIC rubble_sim PRIVATE rubble_io)
target_compile_definitions(rubble_scenes PRIVATE RUBBLE_SOURCE_DIR="${CMAKE_SOURCE_DIR}")
# Included as "scenes/<file>.h", from an include root that holds only this folder.
set(root "${CMAKE_BINARY_DIR}/include_scenes")
file(MAKE_DIRECTORY "${root}")
if(NOT EXISTS "${root}/scenes")
  file(CREATE_LINK "${CMAKE_CURRENT_SOURCE_DIR}" "${root}/scenes" SYMBOLIC)
endif()
target_include_directories(rubble_scenes PUBLIC "${root}")
