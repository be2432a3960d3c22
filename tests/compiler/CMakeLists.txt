# Compiler tests. Data-driven suites read the files beside them:
#   golden/*.lsl, paper/*.lsl  -> NAME.lsl.expected.{330,450,es300}.glsl (LIGHTSHOP_UPDATE_GOLDEN=1 rewrites)
#   fail/*.lsl, paper/*typo*   -> diagnostics annotated on the lines they refer to (`//~ error[CODE]@COL: text`)
add_executable(compiler_tests
  support.cpp lexer_test.cpp parser_test.cpp checker_test.cpp golden_test.cpp fail_test.cpp hostile_test.cpp
  codes_test.cpp lsc_cli_test.cpp vocabulary_test.cpp writer_test.cpp analyze_edit_test.cpp
  evaluation_order_test.cpp imports_test.cpp shape_test.cpp)
target_include_directories(compiler_tests PRIVATE ${PROJECT_SOURCE_DIR}/compiler/src)
target_compile_definitions(compiler_tests PRIVATE
  LIGHTSHOP_COMPILER_TEST_DIR="${CMAKE_CURRENT_SOURCE_DIR}"
  LSC_PATH="$<TARGET_FILE:lsc>")
target_link_libraries(compiler_tests PRIVATE lightshop_compiler lightshop_import_files lightshop_scene lightshop_test_support lightshop_warnings GTest::gtest_main
  nlohmann_json::nlohmann_json
  glslang::glslang glslang::SPIRV glslang::glslang-default-resource-limits)
add_dependencies(compiler_tests lsc)
include(GoogleTest)
gtest_discover_tests(compiler_tests DISCOVERY_TIMEOUT 60 PROPERTIES LABELS compiler)

# The library reference in docs/language.md is generated from stdlib/library.def.
find_package(Python3 COMPONENTS Interpreter)
if(Python3_Interpreter_FOUND)
  add_test(NAME docs_library_reference_is_current
           COMMAND ${Python3_EXECUTABLE} ${PROJECT_SOURCE_DIR}/scripts/gen-library-docs.py --check)
  set_tests_properties(docs_library_reference_is_current PROPERTIES LABELS compiler)
endif()
