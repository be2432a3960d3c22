# The live window: the session headless (EGL), and the window under Xvfb with xdotool.
add_executable(live_session_tests session_test.cpp trace_test.cpp)
target_link_libraries(live_session_tests PRIVATE lightshop_live lightshop_test_support lightshop_warnings GTest::gtest_main)
include(GoogleTest)
gtest_discover_tests(live_session_tests DISCOVERY_TIMEOUT 60 PROPERTIES ENVIRONMENT "MESA_SHADER_CACHE_DISABLE=true")

# The window's damage tracking, on hand-made Dear ImGui draw data (no window).
find_package(PkgConfig REQUIRED)
pkg_check_modules(imgui REQUIRED IMPORTED_TARGET imgui)
add_executable(live_damage_tests damage_test.cpp ${PROJECT_SOURCE_DIR}/live/ui/damage.cpp)
target_include_directories(live_damage_tests PRIVATE ${PROJECT_SOURCE_DIR}/live/ui)
target_link_libraries(live_damage_tests PRIVATE PkgConfig::imgui lightshop_warnings GTest::gtest_main)
gtest_discover_tests(live_damage_tests DISCOVERY_TIMEOUT 60)

if(TARGET lsrender AND TARGET lsfield)
  find_package(nlohmann_json REQUIRED)
  add_executable(live_window_tests window_test.cpp)
  target_link_libraries(live_window_tests PRIVATE lightshop_warnings nlohmann_json::nlohmann_json GTest::gtest_main)
  target_compile_definitions(live_window_tests PRIVATE LSRENDER_PATH="$<TARGET_FILE:lsrender>"
                             LSFIELD_PATH="$<TARGET_FILE:lsfield>"
                             EXAMPLES_BUILD_DIR="${CMAKE_BINARY_DIR}/tests/runtime/examples"
                             EXAMPLES_SOURCE_DIR="${PROJECT_SOURCE_DIR}/examples"
                             LIVE_SHOTS_DIR="${CMAKE_CURRENT_BINARY_DIR}/shots")
  add_dependencies(live_window_tests lsrender lsfield)
  # One window serves the steps of a test in order, so each test is one ctest entry.
  add_test(NAME live.window COMMAND live_window_tests --gtest_filter=LiveWindow.EditTweakNavigateCapture)
  add_test(NAME live.window_focus COMMAND live_window_tests --gtest_filter=LiveWindow.ClickToFocus)
  add_test(NAME live.window_toy COMMAND live_window_tests --gtest_filter=LiveWindow.ToySceneScreenshot)
  add_test(NAME live.window_typing COMMAND live_window_tests --gtest_filter=LiveWindow.TypingLikePeople)
  # The same on a busy machine: two CPU-bound processes beside the window.
  add_test(NAME live.window_typing_busy COMMAND live_window_tests --gtest_filter=LiveWindow.TypingLikePeople)
  set_tests_properties(live.window_typing_busy PROPERTIES ENVIRONMENT "LIVE_TEST_LOAD=2")
  add_test(NAME live.window_refine COMMAND live_window_tests --gtest_filter=LiveWindow.RefinementReachesTheLoopsImage)
  add_test(NAME live.window_heavy COMMAND live_window_tests --gtest_filter=LiveWindow.HeavyFramesLeaveTheWindowAnswering)
  add_test(NAME live.window_animation COMMAND live_window_tests --gtest_filter=LiveWindow.AnimationPlaysPausesAndScrubs)
  set_tests_properties(live.window live.window_focus live.window_toy live.window_typing live.window_typing_busy live.window_refine
                       live.window_heavy live.window_animation PROPERTIES TIMEOUT 300)
  set_tests_properties(live.window_toy live.window_refine live.window_heavy PROPERTIES FIXTURES_REQUIRED
                       runtime_examples)
endif()

# The window's key queue against Dear ImGui's text widget (no window).
add_executable(live_key_queue_tests key_queue_test.cpp ${PROJECT_SOURCE_DIR}/live/ui/key_queue.cpp)
target_include_directories(live_key_queue_tests PRIVATE ${PROJECT_SOURCE_DIR}/live/ui)
target_link_libraries(live_key_queue_tests PRIVATE PkgConfig::imgui lightshop_warnings GTest::gtest_main)
gtest_discover_tests(live_key_queue_tests DISCOVERY_TIMEOUT 60)
