# The host-program example: a GLFW OpenGL scene with light-field objects through the C API.
add_executable(lightshop_host host.cpp)
target_link_libraries(lightshop_host PRIVATE lightshop_runtime lightshop_warnings glfw)
set_target_properties(lightshop_host PROPERTIES OUTPUT_NAME host)
