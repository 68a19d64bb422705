# rubble_sim: the DEM core. Knows no GL, no render, no app (DESIGN.md §1).
find_package(tomlplusplus REQUIRED)

add_library(rubble_sim STATIC
  angular_modes.cpp
  atomic_file.cpp
  backend_registry.cpp
  checkpoint.cpp
  export_formats.cpp
  io/frame_import.cpp
  io/lammps_deck.cpp
  io/run_import.cpp
  io/vtk_export.cpp
  contact_restitution.cpp
  grains.cpp
  json_writer.cpp
  observables.cpp
  placement.cpp
  quake_schedule.cpp
  relax.cpp
  run_analysis.cpp
  scene_io.cpp
  scene_params.cpp
  segregation_fit.cpp
  series.cpp
  snapshot.cpp
  stability.cpp
  trajectory.cpp
  world.cpp
  backends/soft/neighbor_list.cpp
  backends/soft/soft_backend.cpp
)
rubble_expose_headers(rubble_sim sim)
# The stepping hot path at -O3 so its O(n) sweeps vectorise (GCC 12's -O2 cost model refuses
# loops that need an epilogue). Element-wise IEEE operations only: the bits do not change.
set_source_files_properties(backends/soft/soft_backend.cpp backends/soft/neighbor_list.cpp
  PROPERTIES COMPILE_OPTIONS "$<$<CONFIG:Release>:-O3>")
find_package(Eigen3 3.3 REQUIRED NO_MODULE)
target_link_libraries(rubble_sim PRIVATE tomlplusplus::tomlplusplus Eigen3::Eigen)

if(RUBBLE_WITH_BOX2D)
  find_package(box2d 2.4.1...<3.0 QUIET)  # 2.4.1: per-fixture restitution threshold; 3.x is another API
  if(box2d_FOUND)
    message(STATUS "Box2D ${box2d_VERSION} found: building the box2d backend")
    add_subdirectory(backends/box2d)
  else()
    message(WARNING "Box2D not found (install libbox2d-dev): the box2d backend will report "
                    "itself as not built")
  endif()
endif()
