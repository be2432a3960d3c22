# The light-field mode table (modes/modes.def) and what is generated from it: the C++ enums and
# spellings every layer uses, the GLSL library's constants, and the page's web/src/modes.ts.
add_executable(modes_tests modes_test.cpp)
target_link_libraries(modes_tests PRIVATE lightshop_scene lightshop_lightfield lightshop_stdlib lightshop_warnings GTest::gtest_main)
include(GoogleTest)
gtest_discover_tests(modes_tests DISCOVERY_TIMEOUT 60)
add_test(NAME modes.typescript COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/check_typescript.sh $<TARGET_FILE:lightshop-modes>
                                       ${PROJECT_SOURCE_DIR}/web/src/modes.ts)
