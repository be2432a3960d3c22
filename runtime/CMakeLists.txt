# The runtime library: GL contexts (EGL surfaceless, OSMesa, GLFW), light-field textures, program
# binding (docs/glsl-interface.md), image output. GL entry points come from the context's
# getProcAddress (src/gl.cpp), so libGL/libOpenGL is never linked.
find_package(OpenGL REQUIRED COMPONENTS EGL)
find_package(PkgConfig REQUIRED)
if(NOT TARGET PkgConfig::OSMesa)
  pkg_check_modules(OSMesa REQUIRED IMPORTED_TARGET GLOBAL osmesa)
endif()
find_package(glfw3 REQUIRED)
# OpenImageIO::OpenImageIO is found (and made global) by lightfield/, which comes first.

file(GLOB LIGHTSHOP_RUNTIME_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/src/*.cpp)
add_library(lightshop_runtime STATIC ${LIGHTSHOP_RUNTIME_SOURCES})
target_include_directories(lightshop_runtime PUBLIC include)
target_link_libraries(lightshop_runtime
  PUBLIC lightshop_compiler lightshop_scene lightshop_scene_contents lightshop_lightfield lightshop_interp
  PRIVATE lightshop_input lightshop_import_files lightshop_warnings OpenGL::EGL PkgConfig::OSMesa glfw nlohmann_json::nlohmann_json)

# Video files (runtime/src/video.cpp) through FFmpeg's libraries, when they are installed: without
# them the rest builds and a video output is refused with R0203. LIGHTSHOP_WITH_VIDEO=OFF leaves
# them out even when present.
option(LIGHTSHOP_WITH_VIDEO "Encode MP4, WebM and GIF outputs through FFmpeg's libraries when found" ON)
if(LIGHTSHOP_WITH_VIDEO)
  pkg_check_modules(FFmpeg IMPORTED_TARGET GLOBAL libavcodec libavformat libavutil libswscale)
endif()
# pkg_check_modules keeps FFmpeg_FOUND in the cache: a build folder configured with the option ON
# and then OFF still has it, so the option is asked again here.
if(LIGHTSHOP_WITH_VIDEO AND FFmpeg_FOUND)
  target_link_libraries(lightshop_runtime PRIVATE PkgConfig::FFmpeg)
  target_compile_definitions(lightshop_runtime PRIVATE LIGHTSHOP_HAVE_FFMPEG=1)
  message(STATUS "Video output: FFmpeg ${FFmpeg_libavcodec_VERSION}")
elseif(NOT LIGHTSHOP_WITH_VIDEO)
  target_compile_definitions(lightshop_runtime PRIVATE LIGHTSHOP_VIDEO_OFF=1)
  message(STATUS "Video output: off (LIGHTSHOP_WITH_VIDEO=OFF)")
else()
  message(STATUS "Video output: off (FFmpeg's libavcodec, libavformat, libswscale not found)")
endif()
