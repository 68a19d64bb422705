# C++ examples of the library (one file each); the shell-script examples need no build.
if(TARGET rubble_render)
  add_executable(record_frames record_frames.cpp)
  target_link_libraries(record_frames PRIVATE rubble_render)
  set_target_properties(record_frames PROPERTIES RUNTIME_OUTPUT_DIRECTORY "${CMAKE_BINARY_DIR}/examples")
endif()
