# Tests of render/: GL-free scene building, layout, colormaps, fonts and PNG (render_unit_tests),
# and pixels of small OSMesa renders and a decoded movie (render_gl_tests).
rubble_test(render_unit_tests
  SOURCES
    colormap_test.cpp
    figure_layout_test.cpp
    figure_test.cpp
    font_test.cpp
    grain_values_test.cpp
    png_io_test.cpp
    scene_builder_test.cpp
    yuv_test.cpp
  LIBS rubble_render)

# Figures 3-10 from synthetic runs (render/plot/paper_figures.cpp, psi_figure.cpp).
rubble_test(plot_unit_tests
  SOURCES paper_figures_test.cpp psi_figure_test.cpp
  LIBS rubble_plot rubble_render)

# The movie test decodes with the same ffmpeg libraries (imported GLOBAL by render/).
rubble_test(render_gl_tests
  SOURCES
    renderer_test.cpp
    movie_writer_test.cpp
  LIBS rubble_render PkgConfig::RUBBLE_AV
  LABELS render)

# examples/record_frames.cpp against its expected picture.
rubble_test(example_tests
  SOURCES example_record_frames_test.cpp
  LIBS rubble_render
  LABELS examples render)
add_dependencies(example_tests record_frames)

# Smoke tests of the picture examples (examples/*.sh), shrunk to a few quakes and frames.
set(smoke "${CMAKE_BINARY_DIR}/examples_smoke")
foreach(example fig2_grid lobe_movie slow_quake_movie force_chains)
  add_test(NAME examples.${example}
    COMMAND env RUBBLE=${CMAKE_BINARY_DIR}/rubble QUAKES=2 PANELS=0,1,2 QUAKE=1 FRAMES_EVERY=1s
            RUN=${smoke}/${example} OUT=${smoke}/${example}.out
            bash ${CMAKE_SOURCE_DIR}/examples/${example}.sh
    WORKING_DIRECTORY ${CMAKE_SOURCE_DIR})
  set_tests_properties(examples.${example} PROPERTIES LABELS examples)
endforeach()
