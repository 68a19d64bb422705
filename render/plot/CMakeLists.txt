# rubble_plot: PLplot (cairo drivers) behind a small declarative API. Used by app/ for Ψ plots,
# the paper's sweep figures and backend comparisons.
find_package(PkgConfig REQUIRED)
pkg_check_modules(PLPLOT REQUIRED IMPORTED_TARGET plplot)
add_library(rubble_plot STATIC plot.cpp)
target_link_libraries(rubble_plot PUBLIC rubble_io PRIVATE PkgConfig::PLPLOT)
rubble_expose_headers(rubble_plot render)
