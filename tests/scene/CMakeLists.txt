# fail/*.toml: scene files with the diagnostics they give annotated beside their lines
# (`#~ error[CODE]@COL: text`, tests/common/expectations.h), one test each.
add_executable(scene_tests scene_test.cpp fail_test.cpp animation_test.cpp)
target_compile_definitions(scene_tests PRIVATE LIGHTSHOP_SCENE_FAIL_DIR="${CMAKE_CURRENT_SOURCE_DIR}/fail")
target_link_libraries(scene_tests PRIVATE lightshop_scene lightshop_test_support lightshop_warnings GTest::gtest_main)
include(GoogleTest)
gtest_discover_tests(scene_tests DISCOVERY_TIMEOUT 60)
