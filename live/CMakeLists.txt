# The live window (docs/live.md). lightshop_live: the session behind it — documents, debounced
# builds, problems, parameters, camera navigation, adaptive resolution, captures — with no window,
# so tests drive it headless. lightshop_live_ui: the Dear ImGui front end on a GLFW window.
add_library(lightshop_live STATIC src/session.cpp src/render_worker.cpp src/parameters.cpp src/navigation.cpp src/adaptive.cpp
            src/capture.cpp src/highlight.cpp src/frame_pixel.cpp)
target_include_directories(lightshop_live PUBLIC include)
target_link_libraries(lightshop_live PUBLIC lightshop_runtime PRIVATE lightshop_input lightshop_warnings)

find_package(PkgConfig REQUIRED)
find_package(glfw3 REQUIRED)
# Debian's libimgui-dev: the library with its GLFW and OpenGL 3 backends, and stb (PNG writing).
pkg_check_modules(imgui REQUIRED IMPORTED_TARGET imgui)
add_library(lightshop_live_ui STATIC ui/window.cpp ui/input.cpp ui/panels.cpp ui/editor.cpp ui/probe.cpp ui/damage.cpp
            ui/key_queue.cpp)
target_include_directories(lightshop_live_ui PRIVATE ui)
target_link_libraries(lightshop_live_ui PUBLIC lightshop_live
  PRIVATE lightshop_warnings PkgConfig::imgui glfw nlohmann_json::nlohmann_json ${CMAKE_DL_LIBS})
