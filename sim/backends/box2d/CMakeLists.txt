# The Box2D cross-check backend: the only place <box2d/box2d.h> is included (box2d_backend.cpp;
# its header is Box2D-free). Added by sim/CMakeLists.txt when RUBBLE_WITH_BOX2D and Box2D is found.
target_sources(rubble_sim PRIVATE box2d_backend.cpp)
target_link_libraries(rubble_sim PUBLIC box2d::box2d)
target_compile_definitions(rubble_sim PRIVATE RUBBLE_HAVE_BOX2D=1)
# Lets tests/ add the Box2D-only suites (imported targets are not visible outside sim/).
set_property(GLOBAL PROPERTY RUBBLE_HAVE_BOX2D ON)
