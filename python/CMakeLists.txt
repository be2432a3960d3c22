# The Python package `lightshop`: the extension module lightshop._lightshop (pybind11) over the
# libraries, and the pure-Python layer in lightshop/. Built when pybind11 and the Python headers are
# found (Debian: pybind11-dev, python3-dev); `pip install .` builds it through scikit-build-core.
find_package(Python COMPONENTS Interpreter Development.Module)
if(Python_FOUND)
  find_package(pybind11 CONFIG)
endif()
if(NOT Python_FOUND OR NOT pybind11_FOUND)
  message(STATUS "Python package: not built (needs pybind11 and the Python headers)")
  return()
endif()

# NO_EXTRAS: no link-time optimisation (the link stays quick in CI); symbols are hidden below.
pybind11_add_module(_lightshop MODULE NO_EXTRAS src/module.cpp)
set_target_properties(_lightshop PROPERTIES CXX_VISIBILITY_PRESET hidden VISIBILITY_INLINES_HIDDEN ON)
target_link_libraries(_lightshop PRIVATE lightshop_runtime lightshop_import_files lightshop_input lightshop_warnings)
# The static libraries' symbols stay inside the module: only PyInit__lightshop is exported.
target_link_options(_lightshop PRIVATE -Wl,--exclude-libs,ALL)
# build/python is an importable tree: the module beside a copy of the package's files.
set(LIGHTSHOP_PYTHON_TREE ${CMAKE_BINARY_DIR}/python CACHE INTERNAL "")
set_target_properties(_lightshop PROPERTIES LIBRARY_OUTPUT_DIRECTORY ${LIGHTSHOP_PYTHON_TREE}/lightshop)
file(GLOB python_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/lightshop/*)
# OpenImageIO's module, loaded the first time a file other than a PNG is read or written, is
# looked for beside the extension module (lightfield/src/image_codec.cpp).
add_dependencies(_lightshop lightshop_oiio)
add_custom_command(TARGET _lightshop POST_BUILD
                   COMMAND ${CMAKE_COMMAND} -E copy_if_different ${python_sources} $<TARGET_FILE:lightshop_oiio>
                           ${LIGHTSHOP_PYTHON_TREE}/lightshop/)
set(LIGHTSHOP_PYTHON_EXECUTABLE ${Python_EXECUTABLE} CACHE INTERNAL "")

install(TARGETS _lightshop LIBRARY DESTINATION lightshop COMPONENT python)
install(FILES $<TARGET_FILE:lightshop_oiio> DESTINATION lightshop COMPONENT python)
install(DIRECTORY lightshop/ DESTINATION lightshop COMPONENT python)
