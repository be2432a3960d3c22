# Light-field library and lsfield tests. Real datasets are found through LIGHTSHOP_DATA or
# ../shared/data beside the checkout; tests that need them skip when they are absent.
file(GLOB LIGHTFIELD_TEST_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*_test.cpp)
add_executable(lightfield_tests ${LIGHTFIELD_TEST_SOURCES})
target_link_libraries(lightfield_tests PRIVATE lightshop_lightfield lightshop_input lightshop_test_support lightshop_warnings
                      GTest::gtest_main Threads::Threads)
target_compile_definitions(lightfield_tests PRIVATE
  LIGHTSHOP_DEFAULT_DATA="${PROJECT_SOURCE_DIR}/../shared/data"
  LSFIELD_EXE="$<TARGET_FILE:lsfield>")
if(CMAKE_CXX_COMPILER_ID STREQUAL "GNU" AND CMAKE_CXX_COMPILER_VERSION VERSION_LESS 13)
  target_compile_options(lightfield_tests PRIVATE -Wno-restrict)  # GCC bug 105329
endif()
add_dependencies(lightfield_tests lsfield)
include(GoogleTest)
gtest_discover_tests(lightfield_tests
  PROPERTIES LABELS "lightfield" TIMEOUT 120
  DISCOVERY_TIMEOUT 30)
# The import tests read the datasets with OpenImageIO directly, as an independent decoder.
target_link_libraries(lightfield_tests PRIVATE OpenImageIO::OpenImageIO nlohmann_json::nlohmann_json)
