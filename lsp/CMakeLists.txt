# The language server, in rust-analyzer's layering:
#   lightshop_lsp_protocol  JSON-RPC framing, UTF-16 positions, the document store (no compiler)
#   lightshop_ide           plain functions over compiler::Analysis, byte offsets in and out;
#                           knows nothing of LSP or JSON
#   lightshop_lsp_server    the protocol: requests to ide calls, debounced diagnostics, scenes
#   lightshop-lsp           the executable
add_library(lightshop_lsp_protocol STATIC
  server/src/document_store.cpp
  server/src/json_rpc.cpp
  server/src/line_index.cpp
  server/src/uri.cpp)
target_include_directories(lightshop_lsp_protocol PUBLIC server/include)
target_link_libraries(lightshop_lsp_protocol PUBLIC nlohmann_json::nlohmann_json PRIVATE lightshop_warnings)

file(GLOB LIGHTSHOP_IDE_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/ide/src/*.cpp)
add_library(lightshop_ide STATIC ${LIGHTSHOP_IDE_SOURCES})
target_include_directories(lightshop_ide PUBLIC ide/include)
target_link_libraries(lightshop_ide PUBLIC lightshop_compiler PRIVATE lightshop_warnings)

add_library(lightshop_lsp_server STATIC server/src/server.cpp server/src/document_requests.cpp
            server/src/diagnostic_json.cpp
            server/src/stdio.cpp server/src/workspace.cpp)
target_include_directories(lightshop_lsp_server PUBLIC server/include)
# Shaders are checked against their scene (the scene library finds and parses it).
target_link_libraries(lightshop_lsp_server
  PUBLIC lightshop_lsp_protocol lightshop_compiler lightshop_scene
  PRIVATE lightshop_ide lightshop_input lightshop_import_files lightshop_warnings Threads::Threads)
# With the light-field library, scene light fields are checked for what they hold (E0401), as
# lsrender checks them.
if(LIGHTSHOP_WITH_RUNTIME)
  target_link_libraries(lightshop_lsp_server PRIVATE lightshop_scene_contents)
  target_compile_definitions(lightshop_lsp_server PRIVATE LIGHTSHOP_HAVE_LIGHT_FIELD_CONTENTS=1)
endif()

add_executable(lightshop-lsp main.cpp)
target_link_libraries(lightshop-lsp PRIVATE lightshop_lsp_server lightshop_warnings)
# With the runtime, lsp/tracer/ (added after it) plugs `lightshop/tracePixel` in.

# The latency benchmark (bench/lsp_bench.cpp; results in docs/performance.md).
add_executable(lsp_bench ${CMAKE_CURRENT_SOURCE_DIR}/../bench/lsp_bench.cpp)
target_link_libraries(lsp_bench PRIVATE lightshop_lsp_server lightshop_ide lightshop_warnings)
