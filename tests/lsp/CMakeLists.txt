# Language server tests: protocol units, transcripts (requests in, expected JSON out), robustness
# over every prefix of the examples, a real client (headless Neovim) and the VS Code extension.
add_executable(lsp_protocol_test protocol_test.cpp)
target_link_libraries(lsp_protocol_test PRIVATE lightshop_lsp_protocol GTest::gtest_main lightshop_warnings)
add_test(NAME lsp.protocol COMMAND lsp_protocol_test)

# The formatter lives in the compiler library (`lsc --format` and the server share it).
add_executable(lsp_format_test format_test.cpp)
target_link_libraries(lsp_format_test PRIVATE lightshop_compiler GTest::gtest_main lightshop_warnings)
target_compile_definitions(lsp_format_test PRIVATE LIGHTSHOP_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
add_test(NAME lsp.format COMMAND lsp_format_test)

add_executable(lsp_workspace_test workspace_test.cpp)
target_link_libraries(lsp_workspace_test PRIVATE lightshop_lsp_server lightshop_compiler GTest::gtest_main lightshop_warnings)
add_test(NAME lsp.workspace COMMAND lsp_workspace_test)

# One test per transcript, so that a failure names its conversation.
add_executable(lsp_transcript_test transcript_test.cpp)
target_link_libraries(lsp_transcript_test PRIVATE lightshop_lsp_server lightshop_warnings)
file(GLOB LSP_TRANSCRIPTS CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/transcripts/*.transcript)
foreach(transcript ${LSP_TRANSCRIPTS})
  get_filename_component(name ${transcript} NAME_WE)
  add_test(NAME lsp.transcript.${name} COMMAND lsp_transcript_test ${transcript})
endforeach()

# `lightshop/tracePixel` and the inlay hints of a traced pixel, where the interpreter is built.
if(TARGET lightshop_lsp_tracer)
  add_executable(lsp_trace_transcript_test transcript_test.cpp)
  target_link_libraries(lsp_trace_transcript_test PRIVATE lightshop_lsp_server lightshop_lsp_tracer lightshop_warnings)
  target_compile_definitions(lsp_trace_transcript_test PRIVATE LIGHTSHOP_TRANSCRIPT_TRACER=1)
  file(GLOB LSP_TRACE_TRANSCRIPTS CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/transcripts-interp/*.transcript)
  foreach(transcript ${LSP_TRACE_TRANSCRIPTS})
    get_filename_component(name ${transcript} NAME_WE)
    add_test(NAME lsp.transcript.${name} COMMAND lsp_trace_transcript_test ${transcript})
  endforeach()
endif()

add_executable(lsp_robustness_test robustness_test.cpp)
target_link_libraries(lsp_robustness_test PRIVATE lightshop_lsp_server lightshop_compiler lightshop_warnings)
# One test per folder, so that they run in parallel.
add_test(NAME lsp.robustness.own COMMAND lsp_robustness_test ${CMAKE_CURRENT_SOURCE_DIR}/robustness)
add_test(NAME lsp.robustness.examples COMMAND lsp_robustness_test ${PROJECT_SOURCE_DIR}/examples)
add_test(NAME lsp.robustness.paper COMMAND lsp_robustness_test ${PROJECT_SOURCE_DIR}/tests/compiler/paper)

find_package(Python3 COMPONENTS Interpreter)
if(Python3_Interpreter_FOUND)
  # Whether the server was built with `lightshop/tracePixel` (only with the runtime's interpreter).
  if(TARGET lightshop_lsp_tracer)
    set(lsp_tracer with-tracer)
  else()
    set(lsp_tracer without-tracer)
  endif()
  add_test(NAME lsp.stdio COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/stdio_test.py
    $<TARGET_FILE:lightshop-lsp> ${lsp_tracer})
endif()

# A real client: headless Neovim (skipped when nvim is not installed).
add_test(NAME lsp.neovim COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/nvim/run.sh $<TARGET_FILE:lightshop-lsp>)
set_tests_properties(lsp.neovim PROPERTIES SKIP_RETURN_CODE 77 TIMEOUT 90)

# The VS Code grammar must match the compiler's keywords, types and library.
add_executable(lsp_textmate_grammar_test textmate_grammar_test.cpp)
target_link_libraries(lsp_textmate_grammar_test PRIVATE lightshop_compiler nlohmann_json::nlohmann_json lightshop_warnings)
add_test(NAME lsp.textmate_grammar COMMAND lsp_textmate_grammar_test
  ${PROJECT_SOURCE_DIR}/editors/vscode/syntaxes/lightshop.tmLanguage.json)

# The VS Code extension builds and packages (skipped without npm or the npm registry).
add_test(NAME lsp.vscode_package COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/vscode/package.sh)
set_tests_properties(lsp.vscode_package PROPERTIES SKIP_RETURN_CODE 77 TIMEOUT 300)
