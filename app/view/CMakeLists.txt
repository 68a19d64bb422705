# rubble_view: `rubble view` and the shell's `view`: the HTTP server (Debian's cpp-httplib), the
# page it serves (app/view/page/, embedded at build time), the panel sources (recorded runs,
# live worlds) and the render thread. Linked into rubble_app; needs the renderer.
find_package(PkgConfig REQUIRED)
find_package(Threads REQUIRED)
# Debian builds cpp-httplib as a library with TLS and compression on; its pkg-config file carries
# the matching defines, which every user of httplib.h must see.
pkg_check_modules(RUBBLE_HTTPLIB REQUIRED IMPORTED_TARGET cpp-httplib)

set(page_files index.html viewer.js viewer.css)
set(page_sources "")
foreach(f ${page_files})
  list(APPEND page_sources "${CMAKE_CURRENT_SOURCE_DIR}/page/${f}")
endforeach()
set(page_cpp "${CMAKE_CURRENT_BINARY_DIR}/page_data.cpp")
list(JOIN page_files "," page_list)  # one argument: a ';' would split the command line
add_custom_command(OUTPUT "${page_cpp}"
  COMMAND ${CMAKE_COMMAND} -DOUT=${page_cpp} -DFILES=${page_list}
          -DBASE=${CMAKE_CURRENT_SOURCE_DIR}/page -P ${CMAKE_CURRENT_SOURCE_DIR}/embed_page.cmake
  DEPENDS ${page_sources} ${CMAKE_CURRENT_SOURCE_DIR}/embed_page.cmake
  COMMENT "Embedding the viewer page"
  VERBATIM)

add_library(rubble_view STATIC
  access_token.cpp
  live_run.cpp
  page_assets.cpp
  panel_source.cpp
  render_worker.cpp
  served_files.cpp
  view_picture.cpp
  view_query.cpp
  view_server.cpp
  "${page_cpp}"
)
target_include_directories(rubble_view PUBLIC "${CMAKE_BINARY_DIR}/include_app")
target_link_libraries(rubble_view PUBLIC rubble_render rubble_io rubble_steer PkgConfig::RUBBLE_HTTPLIB
                      Threads::Threads)
