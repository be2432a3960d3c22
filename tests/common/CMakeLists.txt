# Helpers every test suite shares (tests/common/README.md).
add_library(lightshop_test_support STATIC run_command.cpp expectations.cpp)
target_include_directories(lightshop_test_support PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(lightshop_test_support PUBLIC lightshop_diagnostics PRIVATE lightshop_warnings)
