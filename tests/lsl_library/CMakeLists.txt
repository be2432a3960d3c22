# The library written in LightShop (stdlib/lsl/): its operators run by the reference interpreter
# against independent references, and rendered by lsrender (GL and --backend cpu).
if(NOT (TARGET lsrender AND TARGET lsfield))
  return()
endif()
add_executable(lsl_library_tests library_test.cpp render_test.cpp)
target_include_directories(lsl_library_tests PRIVATE ${PROJECT_SOURCE_DIR}/tests/runtime)
target_link_libraries(lsl_library_tests PRIVATE lightshop_interp lightshop_import_files lightshop_test_support lightshop_warnings
                      OpenImageIO::OpenImageIO GTest::gtest_main)
target_compile_definitions(lsl_library_tests PRIVATE LSL_LIBRARY_DIR="${PROJECT_SOURCE_DIR}/stdlib/lsl"
                           LSRENDER_PATH="$<TARGET_FILE:lsrender>" LSC_PATH="$<TARGET_FILE:lsc>"
                           EXAMPLES_BUILD_DIR="${CMAKE_BINARY_DIR}/tests/runtime/examples"
                           EXAMPLES_SOURCE_DIR="${PROJECT_SOURCE_DIR}/examples")
add_dependencies(lsl_library_tests lsrender lsfield)
include(GoogleTest)
# The rendering cases read the examples' data that runtime.prepare_examples makes.
gtest_discover_tests(lsl_library_tests DISCOVERY_TIMEOUT 60
                     PROPERTIES FIXTURES_REQUIRED runtime_examples ENVIRONMENT "MESA_SHADER_CACHE_DISABLE=true")
