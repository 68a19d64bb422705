# rubble_plot: PLplot (cairo drivers) behind a small declarative API, and the figures built on it:
# Fig. 3 (psi_figure), Figs. 4-10 (paper_figures), the backend comparison (compare_figures).
find_package(PkgConfig REQUIRED)
pkg_check_modules(PLPLOT REQUIRED IMPORTED_TARGET plplot)
add_library(rubble_plot STATIC
  compare_figures.cpp
  paper_figures.cpp
  plot.cpp
  psi_figure.cpp
  report.cpp
)
target_link_libraries(rubble_plot PUBLIC rubble_io PRIVATE PkgConfig::PLPLOT)
rubble_expose_headers(rubble_plot render)
