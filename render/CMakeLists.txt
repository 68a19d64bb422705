# render/: GL-free scene building, the OSMesa renderer, PNG, movies (rubble_render) and plots
# (rubble_plot, in plot/). Depends on sim's public snapshot headers only.
rubble_expose_headers_root(render)
add_subdirectory(plot)
