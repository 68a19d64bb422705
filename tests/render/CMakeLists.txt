# Tests of render/: GL-free scene building, layout, colormaps, fonts and PNG (render_unit_tests),
# and pixels of small OSMesa renders and a decoded movie (render_gl_tests).
rubble_test(render_unit_tests
  SOURCES
    colormap_test.cpp
    figure_layout_test.cpp
    figure_test.cpp
    font_test.cpp
    png_io_test.cpp
    scene_builder_test.cpp
  LIBS rubble_render)

# The movie test decodes with the same ffmpeg libraries (imported GLOBAL by render/).
rubble_test(render_gl_tests
  SOURCES
    renderer_test.cpp
    movie_writer_test.cpp
  LIBS rubble_render PkgConfig::RUBBLE_AV
  LABELS render)
