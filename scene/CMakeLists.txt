# Scene files (docs/scene-format.md): TOML in, cameras / light-field references / uniform values out.
# No GL, no light-field data and no compiler (only its vocabulary and plain types, see
# compiler/CMakeLists.txt): `lsc --scene` links it as well as the runtime.
add_library(lightshop_scene STATIC src/scene.cpp src/camera_attributes.cpp src/attributes.cpp src/discovery.cpp src/animation.cpp)
target_include_directories(lightshop_scene PUBLIC include)
target_link_libraries(lightshop_scene PUBLIC lightshop_diagnostics lightshop_modes lightshop_vocabulary PRIVATE lightshop_input lightshop_warnings tomlplusplus::tomlplusplus)

# The light-field library's answer to "what does this light field hold", as a ContentProbe
# (contents.h); it needs the light-field library, so it is built with the runtime.
if(LIGHTSHOP_WITH_RUNTIME)
  add_library(lightshop_scene_contents STATIC src/contents.cpp)
  target_link_libraries(lightshop_scene_contents PUBLIC lightshop_scene PRIVATE lightshop_lightfield lightshop_warnings)
endif()
