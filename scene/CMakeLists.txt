# Scene files (docs/scene-format.md): TOML in, cameras / light-field references / uniform values out.
# No GL and no light-field data: `lsc --scene` links it as well as the runtime.
add_library(lightshop_scene STATIC src/scene.cpp src/camera_attributes.cpp src/attributes.cpp src/discovery.cpp)
target_include_directories(lightshop_scene PUBLIC include)
target_link_libraries(lightshop_scene PUBLIC lightshop_compiler PRIVATE lightshop_input lightshop_warnings tomlplusplus::tomlplusplus)
