# The light-field data library: data model, manifest, image I/O, packed .lsf files, importers,
# synthetic scenes, ray tables and the CPU reference sampler. No GL.

# Imported targets are directory-scoped; other folders (the runtime) may need the same ones, so
# they are promoted to global once, by whichever folder finds them first.
if(NOT TARGET OpenImageIO::OpenImageIO)
  find_package(OpenImageIO CONFIG REQUIRED)
  # Debian's exported target names /usr/include/opencv4 although OpenCV is an optional
  # dependency that is not installed; CMake refuses targets with missing include directories.
  foreach(tgt OpenImageIO::OpenImageIO OpenImageIO::OpenImageIO_Util)
    get_target_property(dirs ${tgt} INTERFACE_INCLUDE_DIRECTORIES)
    if(dirs)
      list(FILTER dirs EXCLUDE REGEX "opencv")
      set_target_properties(${tgt} PROPERTIES INTERFACE_INCLUDE_DIRECTORIES "${dirs}")
    endif()
  endforeach()
  set(_ls_global OpenImageIO::OpenImageIO OpenImageIO::OpenImageIO_Util)
  foreach(tgt Imath::Imath Imath::ImathConfig Imath::Half)
    if(TARGET ${tgt})
      get_target_property(_is_global ${tgt} IMPORTED_GLOBAL)
      if(NOT _is_global)
        list(APPEND _ls_global ${tgt})
      endif()
    endif()
  endforeach()
  set_target_properties(${_ls_global} PROPERTIES IMPORTED_GLOBAL TRUE)
endif()

# Debian's libsquish.pc has an empty prefix (it names /include), so look the library up directly.
if(NOT TARGET lightshop::squish)
  find_path(SQUISH_INCLUDE_DIR squish.h REQUIRED)
  find_library(SQUISH_LIBRARY squish REQUIRED)
  add_library(lightshop::squish UNKNOWN IMPORTED GLOBAL)
  set_target_properties(lightshop::squish PROPERTIES IMPORTED_LOCATION "${SQUISH_LIBRARY}"
                        INTERFACE_INCLUDE_DIRECTORIES "${SQUISH_INCLUDE_DIR}")
endif()

file(GLOB LIGHTSHOP_LIGHTFIELD_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/src/*.cpp)
add_library(lightshop_lightfield STATIC ${LIGHTSHOP_LIGHTFIELD_SOURCES})
target_include_directories(lightshop_lightfield PUBLIC include PRIVATE src)
target_compile_definitions(lightshop_lightfield PRIVATE LIGHTSHOP_VERSION="${LIGHTSHOP_VERSION_STRING}")
# OpenImageIO is loaded only when a file other than a PNG is read or written
# (src/image_codec.cpp): its module is built beside the library, PNG goes through libpng.
find_package(PNG REQUIRED)
add_library(lightshop_oiio MODULE oiio/oiio_module.cpp)
target_include_directories(lightshop_oiio PRIVATE include src)
target_link_libraries(lightshop_oiio PRIVATE lightshop_input lightshop_modes lightshop_warnings OpenImageIO::OpenImageIO)
set_target_properties(lightshop_oiio PROPERTIES CXX_VISIBILITY_PRESET hidden VISIBILITY_INLINES_HIDDEN ON)
add_dependencies(lightshop_lightfield lightshop_oiio)
set_source_files_properties(src/image_codec.cpp PROPERTIES COMPILE_DEFINITIONS
  "LIGHTSHOP_OIIO_MODULE_NAME=\"$<TARGET_FILE_NAME:lightshop_oiio>\";LIGHTSHOP_OIIO_MODULE_BUILT=\"$<TARGET_FILE:lightshop_oiio>\"")
# Its codes (error.h) are named from the registry of lightshop_diagnostics.
target_link_libraries(lightshop_lightfield
  PUBLIC lightshop_diagnostics lightshop_modes
  PRIVATE lightshop_input lightshop_warnings PNG::PNG ${CMAKE_DL_LIBS} lightshop::squish
          tomlplusplus::tomlplusplus Threads::Threads)
# g++ 12 at -O2/-O3 reports false -Wrestrict errors inside std::string concatenation
# (GCC bug 105329); the warning stays on for every other target.
if(CMAKE_CXX_COMPILER_ID STREQUAL "GNU" AND CMAKE_CXX_COMPILER_VERSION VERSION_LESS 13)
  target_compile_options(lightshop_lightfield PRIVATE -Wno-restrict)
endif()
# The depth estimate's inner loops (rows of costs over the views) vectorise only with GCC's
# dynamic cost model, which -O2 does not use (docs/depth.md, time figures).
if(CMAKE_CXX_COMPILER_ID STREQUAL "GNU")
  set_source_files_properties(src/depth_estimate.cpp PROPERTIES COMPILE_OPTIONS -fvect-cost-model=dynamic)
endif()
