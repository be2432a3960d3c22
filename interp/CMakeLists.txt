# The reference interpreter: checked LightShop programs run on the CPU with GLSL's semantics,
# sampling through the light-field library's CPU reference sampler; the pixel debugger's trace.
# No GL.
file(GLOB LIGHTSHOP_INTERP_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/src/*.cpp)
add_library(lightshop_interp STATIC ${LIGHTSHOP_INTERP_SOURCES})
target_include_directories(lightshop_interp PUBLIC include PRIVATE src)
target_link_libraries(lightshop_interp
  PUBLIC lightshop_compiler lightshop_lightfield
  PRIVATE lightshop_compiler_tree lightshop_warnings nlohmann_json::nlohmann_json)
