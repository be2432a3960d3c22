# The WebAssembly build of the compiler, the standard library, the scene parser, the light-field
# manifest parser and the ide layer — the same sources the native tools and the language server
# build — behind the small C API of api.cpp. Configured by scripts/web.sh with emcmake:
#   emcmake cmake -S web/wasm -B build/wasm -G Ninja -DCMAKE_BUILD_TYPE=Release
# glslang is not built for the browser: LIGHTSHOP_GLSLANG_VALIDATION is OFF and the browser's
# WebGL compiler validates the generated GLSL (docs/web.md).
cmake_minimum_required(VERSION 3.25)
project(LightShopWasm LANGUAGES C CXX)

if(NOT EMSCRIPTEN)
  message(FATAL_ERROR "web/wasm is the WebAssembly build: configure it with emcmake (scripts/web.sh)")
endif()

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
get_filename_component(LIGHTSHOP_ROOT ${CMAKE_CURRENT_SOURCE_DIR}/../.. ABSOLUTE)

# The version, from the one place it is declared.
file(STRINGS ${LIGHTSHOP_ROOT}/CMakeLists.txt project_line REGEX "^project\\(LightShop VERSION")
string(REGEX MATCH "[0-9]+\\.[0-9]+\\.[0-9]+" LIGHTSHOP_VERSION_STRING "${project_line}")

# Exceptions are caught where the code catches them: the scene parser and the manifest parser
# (toml++ throws its parse errors; the light-field library throws lightfield::Error) and
# manifest_api.cpp. Debian's Emscripten ships its system libraries prebuilt in a frozen cache,
# with the JavaScript-based exception support (libc++-except) but not the wasm-EH one, and that
# support makes every call from a function with something to clean up a call through JavaScript
# (invoke_*): built everywhere, it made the page's compile 3× slower than native. So the
# compiler, the standard library and the ide layer, which catch nothing, are built without it
# (EXCEPTION_CATCHING_TARGETS below); an exception could only cross them as an internal error.
add_link_options(-sDISABLE_EXCEPTION_CATCHING=0)

# What Emscripten 3.1.6's libc++ lacks (compat/memory_resource, compat/float_to_chars.h).
include_directories(BEFORE SYSTEM ${CMAKE_CURRENT_SOURCE_DIR}/compat)

add_library(lightshop_warnings INTERFACE)
target_compile_options(lightshop_warnings INTERFACE -Wall -Wextra -Wpedantic -Wno-missing-field-initializers -Werror)

# Header-only libraries from the host's Debian packages, seen through a folder that holds only
# them, so no other host header can shadow the Emscripten sysroot's.
set(host_include ${CMAKE_BINARY_DIR}/host-include)
file(MAKE_DIRECTORY ${host_include})
foreach(dir toml++ nlohmann)
  if(NOT EXISTS /usr/include/${dir})
    message(FATAL_ERROR "/usr/include/${dir} is missing: run scripts/install-deps.sh")
  endif()
  file(CREATE_LINK /usr/include/${dir} ${host_include}/${dir} SYMBOLIC)
endforeach()
add_library(tomlplusplus::tomlplusplus INTERFACE IMPORTED)
target_include_directories(tomlplusplus::tomlplusplus SYSTEM INTERFACE ${host_include})
target_compile_definitions(tomlplusplus::tomlplusplus INTERFACE TOML_HEADER_ONLY=1)
add_library(nlohmann_json::nlohmann_json INTERFACE IMPORTED)
target_include_directories(nlohmann_json::nlohmann_json SYSTEM INTERFACE ${host_include})

set(LIGHTSHOP_GLSLANG_VALIDATION OFF CACHE BOOL "" FORCE)
include(${LIGHTSHOP_ROOT}/cmake/EmbedFiles.cmake)
add_subdirectory(${LIGHTSHOP_ROOT}/input input)
add_subdirectory(${LIGHTSHOP_ROOT}/diagnostics diagnostics)
add_subdirectory(${LIGHTSHOP_ROOT}/modes modes)
add_subdirectory(${LIGHTSHOP_ROOT}/stdlib stdlib)
add_subdirectory(${LIGHTSHOP_ROOT}/compiler compiler)
add_subdirectory(${LIGHTSHOP_ROOT}/scene scene)
# Only lightshop_ide and the protocol's positions are built from lsp/ (the server's targets, the
# only ones that name Threads, are left out of `all`).
add_library(Threads::Threads INTERFACE IMPORTED)
add_subdirectory(${LIGHTSHOP_ROOT}/lsp lsp EXCLUDE_FROM_ALL)

# The manifest parser of the light-field library (the rest of it needs image libraries).
add_library(lightshop_manifest STATIC ${LIGHTSHOP_ROOT}/lightfield/src/manifest.cpp
                                      ${LIGHTSHOP_ROOT}/lightfield/src/error.cpp)
target_include_directories(lightshop_manifest PUBLIC ${LIGHTSHOP_ROOT}/lightfield/include)
target_link_libraries(lightshop_manifest PUBLIC lightshop_diagnostics lightshop_modes PRIVATE lightshop_input tomlplusplus::tomlplusplus)
target_compile_options(lightshop_manifest PRIVATE -include ${CMAKE_CURRENT_SOURCE_DIR}/compat/float_to_chars.h)

set(EXCEPTION_CATCHING_TARGETS lightshop_scene lightshop_manifest)
foreach(target ${EXCEPTION_CATCHING_TARGETS})
  target_compile_options(${target} PRIVATE -sDISABLE_EXCEPTION_CATCHING=0)
endforeach()

# The focal distance of click to focus (CameraDepth::focal_distance, the live window's) and the
# display calibration's parser and uniforms (the panel render's), from the runtime's files of them
# that need no GL and no image library; the parser throws runtime::Error, caught in display_api.cpp.
add_executable(lightshop api.cpp manifest_api.cpp display_api.cpp ${LIGHTSHOP_ROOT}/runtime/src/focal_distance.cpp
                         ${LIGHTSHOP_ROOT}/runtime/src/display_calibration.cpp)
target_include_directories(lightshop PRIVATE ${LIGHTSHOP_ROOT}/runtime/include ${CMAKE_CURRENT_SOURCE_DIR})
set_source_files_properties(manifest_api.cpp display_api.cpp ${LIGHTSHOP_ROOT}/runtime/src/display_calibration.cpp
                            PROPERTIES COMPILE_OPTIONS -sDISABLE_EXCEPTION_CATCHING=0)
target_link_libraries(lightshop PRIVATE lightshop_ide lightshop_lsp_protocol lightshop_scene lightshop_compiler lightshop_manifest
                                        nlohmann_json::nlohmann_json lightshop_warnings)
# The exported functions and runtime methods, declared once in exports.def (api.h declares the
# functions from it, types.cpp writes their TypeScript).
set_property(DIRECTORY APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/exports.def)
file(STRINGS ${CMAKE_CURRENT_SOURCE_DIR}/exports.def export_lines REGEX "^LIGHTSHOP_(EXPORT|RUNTIME)\\(")
set(exported _malloc _free)
set(runtime_methods)
foreach(line ${export_lines})
  if(line MATCHES "^LIGHTSHOP_EXPORT\\(([a-z_0-9]+),")
    list(APPEND exported _${CMAKE_MATCH_1})
  elseif(line MATCHES "^LIGHTSHOP_RUNTIME\\(([A-Za-z_0-9]+),")
    list(APPEND runtime_methods ${CMAKE_MATCH_1})
  endif()
endforeach()
list(JOIN runtime_methods "," runtime_methods)
list(JOIN exported "," exported)
target_link_options(lightshop PRIVATE
  -sMODULARIZE=1 -sEXPORT_ES6=1 -sEXPORT_NAME=createLightShop
  -sENVIRONMENT=web,worker,node -sALLOW_MEMORY_GROWTH=1 -sFILESYSTEM=0
  -sEXPORTED_FUNCTIONS=${exported}
  -sEXPORTED_RUNTIME_METHODS=${runtime_methods}
  $<$<CONFIG:Release>:-O3>)
set_target_properties(lightshop PROPERTIES SUFFIX ".mjs")

# The module's TypeScript declarations (lightshop.d.ts, which the page's type check reads;
# docs/web.md): written by types.cpp, run with Node.js, from exports.def, api_shape.def and the
# compiler's shape/interface.def, so the page's calls and the JSON it reads are the C++'s.
add_executable(lightshop_types types.cpp)
target_include_directories(lightshop_types PRIVATE ${LIGHTSHOP_ROOT}/compiler/include ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(lightshop_types PRIVATE lightshop_warnings)
# Instantiated synchronously: Emscripten 3.1.6 would fetch() the .wasm by its path, which Node.js 18+
# has but cannot do for a file.
target_link_options(lightshop_types PRIVATE -sENVIRONMENT=node -sWASM_ASYNC_COMPILATION=0)
# The host's Node.js itself (the toolchain's emulator setting adds a flag this Node.js refuses).
find_program(LIGHTSHOP_NODE NAMES node nodejs REQUIRED)
set(typescript_out ${CMAKE_CURRENT_BINARY_DIR}/lightshop.d.ts)
add_custom_command(OUTPUT ${typescript_out}
                   COMMAND sh -c "\"$1\" \"$2\" > \"$3.tmp\" && mv \"$3.tmp\" \"$3\"" types
                           ${LIGHTSHOP_NODE} $<TARGET_FILE:lightshop_types> ${typescript_out}
                   DEPENDS lightshop_types VERBATIM)
add_custom_target(lightshop_typescript ALL DEPENDS ${typescript_out})
