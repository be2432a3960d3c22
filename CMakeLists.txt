cmake_minimum_required(VERSION 3.25)

# `pip install .` over a tree CMake has already built (tests/python/install.sh): the wheel takes
# that tree's extension module and the package's files; nothing is compiled again.
if(LIGHTSHOP_PYTHON_PREBUILT)
  project(LightShop VERSION 0.1.0 LANGUAGES NONE)
  file(GLOB _ls_module "${LIGHTSHOP_PYTHON_PREBUILT}/python/lightshop/_lightshop*.so")
  if(NOT _ls_module)
    message(FATAL_ERROR "${LIGHTSHOP_PYTHON_PREBUILT} has no built Python module (build with pybind11-dev installed)")
  endif()
  add_custom_target(_lightshop)  # the target pyproject.toml builds: already built
  # OpenImageIO's module (lightfield/src/image_codec.cpp) goes beside the extension module.
  file(GLOB _ls_oiio "${LIGHTSHOP_PYTHON_PREBUILT}/python/lightshop/liblightshop_oiio.so")
  install(FILES ${_ls_module} ${_ls_oiio} DESTINATION lightshop COMPONENT python)
  install(DIRECTORY python/lightshop/ DESTINATION lightshop COMPONENT python)
  return()
endif()

project(LightShop VERSION 0.1.0 LANGUAGES C CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)

option(LIGHTSHOP_WERROR "Treat compiler warnings as errors" OFF)
option(LIGHTSHOP_SANITIZE "Build with AddressSanitizer and UndefinedBehaviorSanitizer" OFF)
option(LIGHTSHOP_FUZZ "Build libFuzzer targets (needs clang)" OFF)
option(LIGHTSHOP_BUILD_TESTS "Build the test suite" ON)
# Compiler-only builds (no GL, no image libraries): the compiler, lsc and the language server.
option(LIGHTSHOP_WITH_RUNTIME "Build the light-field library, the runtime, lsfield and lsrender" ON)
# The libraries link into the Python extension module, a shared object.
set(CMAKE_POSITION_INDEPENDENT_CODE ON)
if(SKBUILD)
  # `pip install .` from source: the libraries and the module only.
  set(LIGHTSHOP_BUILD_TESTS OFF CACHE BOOL "" FORCE)
endif()

find_program(CCACHE_PROGRAM ccache)
if(CCACHE_PROGRAM AND NOT CMAKE_CXX_COMPILER_LAUNCHER)
  set(CMAKE_CXX_COMPILER_LAUNCHER "${CCACHE_PROGRAM}")
  set(CMAKE_C_COMPILER_LAUNCHER "${CCACHE_PROGRAM}")
endif()

# Warnings every LightShop target uses; third-party headers are included as SYSTEM. Clang (the
# fuzz build's compiler) has no -Wshadow=local.
add_library(lightshop_warnings INTERFACE)
target_compile_options(lightshop_warnings INTERFACE -Wall -Wextra -Wpedantic $<$<CXX_COMPILER_ID:GNU>:-Wshadow=local>
  -Wno-missing-field-initializers
  # GCC 12 reports false -Wrestrict positives inside libstdc++ string concatenation (GCC bug 105329).
  $<$<CXX_COMPILER_ID:GNU>:-Wno-restrict>
  $<$<BOOL:${LIGHTSHOP_WERROR}>:-Werror>)
if(LIGHTSHOP_SANITIZE)
  # glslang is built without RTTI, so UBSan's vptr check cannot link against it.
  add_compile_options(-fsanitize=address,undefined -fno-sanitize=vptr -fno-omit-frame-pointer -fno-sanitize-recover=undefined)
  add_link_options(-fsanitize=address,undefined)
endif()

if(LIGHTSHOP_FUZZ)
  # Coverage instrumentation for all code (not only the fuzz entry point), with the sanitizers.
  add_compile_options(-fsanitize=fuzzer-no-link,address,undefined -fno-sanitize=vptr -fno-omit-frame-pointer)
  # libFuzzer's convention: the per-pixel loop and trace limits are lowered (docs/fuzzing.md).
  add_compile_definitions(FUZZING_BUILD_MODE_UNSAFE_FOR_PRODUCTION)
  add_link_options(-fsanitize=address,undefined)
endif()

# Find order matters: glslang's config names Threads::Threads.
find_package(Threads REQUIRED)
find_package(glslang CONFIG REQUIRED)
find_package(tomlplusplus REQUIRED)
find_package(nlohmann_json REQUIRED)

set(LIGHTSHOP_VERSION_STRING "${PROJECT_VERSION}")
include(cmake/EmbedFiles.cmake)

add_subdirectory(input)
add_subdirectory(diagnostics)
add_subdirectory(modes)
add_subdirectory(stdlib)
add_subdirectory(compiler)
add_subdirectory(lsc-cli)
set(LIGHTSHOP_COMPONENTS scene lsp)
if(LIGHTSHOP_WITH_RUNTIME)
  list(APPEND LIGHTSHOP_COMPONENTS lightfield interp lsfield-cli runtime live lsrender-cli difftest)
endif()
foreach(dir ${LIGHTSHOP_COMPONENTS})
  add_subdirectory(${dir})
endforeach()
if(LIGHTSHOP_WITH_RUNTIME)
  add_subdirectory(lsp/tracer)
  add_subdirectory(python)
  add_subdirectory(examples/host)
endif()
add_subdirectory(bench)

if(LIGHTSHOP_BUILD_TESTS)
  enable_testing()
  find_package(GTest REQUIRED)
  add_subdirectory(tests)
endif()
add_subdirectory(fuzz)
