# The reference interpreter: semantics against hand-worked values, the library, the trace.
add_executable(interp_tests interp_test.cpp)
target_link_libraries(interp_tests PRIVATE lightshop_interp lightshop_warnings GTest::gtest_main)
include(GoogleTest)
gtest_discover_tests(interp_tests DISCOVERY_TIMEOUT 60)
