# render/: GL-free scene building, the OSMesa renderer, PNG, movies and the picture entry points
# (rubble_render: render/pictures.h), and plots (rubble_plot, render/plot/). Depends on sim/ and
# sim/io/ (trajectories), never the other way round.
#
# OSMesa comes through pkg-config, never through CMake's FindOpenGL module: libGL linked beside
# libOSMesa takes over the gl* entry points and silently breaks the off-screen context
# (docs/RENDERING.md).
# Plots (PLplot) need no GL and are always built; the OSMesa renderer only with RUBBLE_WITH_RENDER.
add_subdirectory(plot)
if(NOT RUBBLE_WITH_RENDER)
  message(STATUS "rubble: renderer off (RUBBLE_WITH_RENDER=OFF): snap and movie report it")
  return()
endif()

find_package(PkgConfig REQUIRED)
pkg_check_modules(RUBBLE_OSMESA REQUIRED IMPORTED_TARGET osmesa)
pkg_check_modules(RUBBLE_AV REQUIRED IMPORTED_TARGET GLOBAL libavcodec libavformat libavutil libswscale)
find_package(PNG REQUIRED)
find_package(Freetype REQUIRED)
find_package(JPEG REQUIRED)  # the viewer's frames (libjpeg-turbo)

add_library(rubble_render STATIC
  color.cpp
  colormap.cpp
  draw_list.cpp
  figure.cpp
  figure_layout.cpp
  font.cpp
  gl_context.cpp
  grain_values.cpp
  image.cpp
  jpeg_io.cpp
  movie_reader.cpp
  movie_writer.cpp
  pictures.cpp
  png_io.cpp
  renderer.cpp
  scene_builder.cpp
  yuv.cpp
)
# The colour conversion runs over every pixel of every movie frame: vectorised at -O3.
set_source_files_properties(yuv.cpp PROPERTIES COMPILE_OPTIONS "$<$<CONFIG:Release>:-O3>")
rubble_expose_headers(rubble_render render)
target_link_libraries(rubble_render
  PUBLIC rubble_io
  PRIVATE PkgConfig::RUBBLE_OSMESA PkgConfig::RUBBLE_AV PNG::PNG Freetype::Freetype JPEG::JPEG)
target_compile_definitions(rubble_render PUBLIC
  RUBBLE_ASSET_DIR="${CMAKE_SOURCE_DIR}/assets"
  RUBBLE_FONT_DIR="/usr/share/fonts/truetype/dejavu")
