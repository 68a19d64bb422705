# render/: GL-free scene building, the OSMesa renderer, PNG, movies (rubble_render) and plots
# (rubble_plot). Depends on sim's public snapshot headers only.
