# Google Benchmark programs (never run by ctest: speed is measured here, not in tests).
find_package(benchmark REQUIRED)

# rubble_bench(<name> SOURCES <files...> LIBS <targets...>)
function(rubble_bench name)
  cmake_parse_arguments(B "" "" "SOURCES;LIBS" ${ARGN})
  add_executable(${name} ${B_SOURCES})
  target_link_libraries(${name} PRIVATE ${B_LIBS} benchmark::benchmark)
  target_compile_definitions(${name} PRIVATE RUBBLE_SOURCE_DIR="${CMAKE_SOURCE_DIR}")
  set_target_properties(${name} PROPERTIES RUNTIME_OUTPUT_DIRECTORY "${CMAKE_BINARY_DIR}/bench")
endfunction()

# The frozen pre-change soft backend, for side-by-side timing only (bench/baseline/soft_baseline.h);
# at -O3 like the solver's hot files (sim/CMakeLists.txt).
add_library(rubble_soft_baseline STATIC baseline/soft_baseline.cpp)
target_link_libraries(rubble_soft_baseline PUBLIC rubble_sim)
target_include_directories(rubble_soft_baseline PUBLIC "${CMAKE_CURRENT_SOURCE_DIR}")
set_source_files_properties(baseline/soft_baseline.cpp
  PROPERTIES COMPILE_OPTIONS "$<$<CONFIG:Release>:-O3>")
rubble_bench(bench_soft_step SOURCES bench_soft_step.cpp LIBS rubble_io rubble_scenes
  rubble_soft_baseline)
rubble_bench(step_instructions SOURCES step_instructions.cpp LIBS rubble_io rubble_scenes
  rubble_soft_baseline)
rubble_bench(grain_order SOURCES grain_order.cpp LIBS rubble_io rubble_scenes)
rubble_bench(quake_energy SOURCES quake_energy.cpp LIBS rubble_io)
rubble_bench(flywheel_study SOURCES flywheel_study.cpp LIBS rubble_io)
rubble_bench(flywheel_plot SOURCES flywheel_plot.cpp LIBS rubble_plot)
rubble_bench(speed_vs_error SOURCES speed_vs_error.cpp LIBS rubble_io rubble_scenes rubble_plot)
find_package(Threads REQUIRED)
target_link_libraries(speed_vs_error PRIVATE Threads::Threads)
rubble_bench(export_lammps_data SOURCES export_lammps_data.cpp LIBS rubble_io)
rubble_bench(core_to_core SOURCES core_to_core.cpp LIBS Threads::Threads)
if(TARGET rubble_render)
  rubble_bench(bench_render SOURCES bench_render.cpp LIBS rubble_render)
  rubble_bench(view_speed SOURCES view_speed.cpp LIBS rubble_view)
  rubble_bench(movie_speed SOURCES movie_speed.cpp LIBS rubble_render PkgConfig::RUBBLE_AV)
endif()
