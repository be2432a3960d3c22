# The light-field modes, one table (modes.def) below every layer that names them: the scene and
# light-field libraries, the standard library's GLSL, the runtime and the bindings. Header-only;
# `lightshop-modes` prints the table for the page (web/src/modes.ts) and checks it.
add_library(lightshop_modes INTERFACE)
target_include_directories(lightshop_modes INTERFACE include)
if(NOT EMSCRIPTEN)
  add_executable(lightshop-modes src/main.cpp)
  target_link_libraries(lightshop-modes PRIVATE lightshop_modes lightshop_warnings)
endif()
