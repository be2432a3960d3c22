# Imports read from the file system (import_files.h): the one ImportLoader lsc, lsrender, the
# runtime, the Python module and the language server read imported files with, through
# lightshop_input's bounded, regular-file-only reads. The compiler library itself has no file system.
set(LIGHTSHOP_LSL_LIBRARY_DIR "${PROJECT_SOURCE_DIR}/stdlib/lsl"
    CACHE PATH "The library of LightShop files importable as lightshop/NAME.lsl, in the build tree")
add_library(lightshop_import_files STATIC src/import_files.cpp)
target_include_directories(lightshop_import_files PUBLIC include)
target_compile_definitions(lightshop_import_files PRIVATE LIGHTSHOP_LSL_LIBRARY_DIR="${LIGHTSHOP_LSL_LIBRARY_DIR}")
target_link_libraries(lightshop_import_files PUBLIC lightshop_compiler PRIVATE lightshop_input lightshop_warnings)
# Installed where library_folder() looks first: share/lightshop/lsl beside the executables' bin/.
if(EXISTS ${LIGHTSHOP_LSL_LIBRARY_DIR})
  install(DIRECTORY ${LIGHTSHOP_LSL_LIBRARY_DIR}/ DESTINATION share/lightshop/lsl FILES_MATCHING PATTERN "*.lsl")
endif()
