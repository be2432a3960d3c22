# The standard library, embedded at build time: library.def (every signature and its
# documentation, as data) and the GLSL implementations in glsl/.
file(GLOB LIGHTSHOP_STDLIB_GLSL CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/glsl/*.glsl)
list(APPEND LIGHTSHOP_STDLIB_GLSL ${CMAKE_CURRENT_SOURCE_DIR}/library.def)
# The camera snippet's display rays (CompileOptions::display_rays), not a snippet of its own.
list(APPEND LIGHTSHOP_STDLIB_GLSL ${CMAKE_CURRENT_SOURCE_DIR}/glsl/display_rays.part)
set(embedded_cpp ${CMAKE_CURRENT_BINARY_DIR}/embedded_stdlib.cpp)
lightshop_embed_files(${embedded_cpp} NAMESPACE lightshop::stdlib FILES ${LIGHTSHOP_STDLIB_GLSL})
add_library(lightshop_stdlib STATIC src/snippets.cpp ${embedded_cpp})
target_include_directories(lightshop_stdlib PUBLIC include)
target_link_libraries(lightshop_stdlib PUBLIC lightshop_modes PRIVATE lightshop_warnings)
