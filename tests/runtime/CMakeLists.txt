# Rendering tests (GL through EGL/OSMesa on llvmpipe) and lsrender as a process.
find_package(OpenGL REQUIRED COMPONENTS EGL)
add_executable(runtime_tests runtime_test.cpp arithmetic_test.cpp c_api_test.cpp loops_test.cpp spirv_test.cpp)
target_link_libraries(runtime_tests PRIVATE lightshop_runtime lightshop_stdlib lightshop_test_support lightshop_warnings GTest::gtest_main OpenGL::EGL
                      OpenImageIO::OpenImageIO)  # an independent reader of what the runtime writes
target_compile_definitions(runtime_tests PRIVATE LIGHTSHOP_DEFAULT_DATA="${PROJECT_SOURCE_DIR}/../shared/data")
include(GoogleTest)
# Pinned shader cache: results must not depend on what an earlier run left in ~/.cache.
gtest_discover_tests(runtime_tests DISCOVERY_TIMEOUT 60 PROPERTIES ENVIRONMENT "MESA_SHADER_CACHE_DISABLE=true")

# processes.h: what a test starts ends with it, also when it fails, crashes or is killed.
add_executable(processes_helper processes_helper.cpp)
target_link_libraries(processes_helper PRIVATE lightshop_warnings GTest::gtest_main)
add_executable(processes_tests processes_test.cpp)
target_link_libraries(processes_tests PRIVATE lightshop_warnings GTest::gtest_main)
target_compile_definitions(processes_tests PRIVATE PROCESSES_HELPER_PATH="$<TARGET_FILE:processes_helper>")
add_dependencies(processes_tests processes_helper)
gtest_discover_tests(processes_tests DISCOVERY_TIMEOUT 60)

if(TARGET lsrender AND TARGET lsfield AND TARGET lsc)
  set(examples_dir ${CMAKE_CURRENT_BINARY_DIR}/examples)
  # The synthetic examples, copied and given their data once per test run (a fixture).
  add_test(NAME runtime.prepare_examples
           COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/prepare_examples.sh ${PROJECT_SOURCE_DIR}/examples ${examples_dir}
                   $<TARGET_FILE:lsfield>)
  set_tests_properties(runtime.prepare_examples PROPERTIES FIXTURES_SETUP runtime_examples)
  add_executable(lsrender_cli_tests cli_test.cpp cli_rendering_test.cpp cli_cpu_backend_test.cpp cli_gpu_test.cpp)
  target_link_libraries(lsrender_cli_tests PRIVATE lightshop_test_support lightshop_warnings OpenImageIO::OpenImageIO GTest::gtest_main)
  target_compile_definitions(lsrender_cli_tests PRIVATE LSRENDER_PATH="$<TARGET_FILE:lsrender>" LSC_PATH="$<TARGET_FILE:lsc>"
                             EXAMPLES_BUILD_DIR="${examples_dir}" EXAMPLES_SOURCE_DIR="${PROJECT_SOURCE_DIR}/examples")
  add_dependencies(lsrender_cli_tests lsrender lsc lsfield)
  gtest_discover_tests(lsrender_cli_tests DISCOVERY_TIMEOUT 60
                       PROPERTIES FIXTURES_REQUIRED runtime_examples ENVIRONMENT "MESA_SHADER_CACHE_DISABLE=true")
  # Scene tracks and camera paths rendered (docs/animation.md).
  add_executable(lsrender_animation_tests animation_test.cpp)
  target_link_libraries(lsrender_animation_tests PRIVATE lightshop_test_support lightshop_warnings OpenImageIO::OpenImageIO GTest::gtest_main)
  target_compile_definitions(lsrender_animation_tests PRIVATE LSRENDER_PATH="$<TARGET_FILE:lsrender>" LSC_PATH="$<TARGET_FILE:lsc>"
                             EXAMPLES_BUILD_DIR="${examples_dir}" EXAMPLES_SOURCE_DIR="${PROJECT_SOURCE_DIR}/examples")
  add_dependencies(lsrender_animation_tests lsrender)
  gtest_discover_tests(lsrender_animation_tests DISCOVERY_TIMEOUT 60
                       PROPERTIES FIXTURES_REQUIRED runtime_examples ENVIRONMENT "MESA_SHADER_CACHE_DISABLE=true")
  # Quilts, sample depths, shards (docs/quilts.md, docs/farm.md).
  add_executable(lsrender_output_tests outputs_test.cpp)
  target_link_libraries(lsrender_output_tests PRIVATE lightshop_test_support lightshop_warnings OpenImageIO::OpenImageIO GTest::gtest_main)
  target_compile_definitions(lsrender_output_tests PRIVATE LSRENDER_PATH="$<TARGET_FILE:lsrender>"
                             LSFIELD_PATH="$<TARGET_FILE:lsfield>")
  add_dependencies(lsrender_output_tests lsrender lsfield)
  gtest_discover_tests(lsrender_output_tests DISCOVERY_TIMEOUT 60 PROPERTIES ENVIRONMENT "MESA_SHADER_CACHE_DISABLE=true")
  # Videos checked with ffprobe and ffmpeg, quilt view cones against a camera plane, progress lines
  # (docs/animation.md, docs/quilts.md).
  add_executable(lsrender_video_tests video_test.cpp)
  target_link_libraries(lsrender_video_tests PRIVATE lightshop_test_support lightshop_warnings OpenImageIO::OpenImageIO GTest::gtest_main)
  target_compile_definitions(lsrender_video_tests PRIVATE LSRENDER_PATH="$<TARGET_FILE:lsrender>"
                             LSFIELD_PATH="$<TARGET_FILE:lsfield>")
  add_dependencies(lsrender_video_tests lsrender lsfield)
  gtest_discover_tests(lsrender_video_tests DISCOVERY_TIMEOUT 60 PROPERTIES ENVIRONMENT "MESA_SHADER_CACHE_DISABLE=true")
  # Panels rendered ray by ray from a Looking Glass calibration (docs/quilts.md, "The panel render").
  add_executable(lsrender_display_tests display_test.cpp)
  target_link_libraries(lsrender_display_tests PRIVATE lightshop_test_support lightshop_warnings OpenImageIO::OpenImageIO GTest::gtest_main)
  target_compile_definitions(lsrender_display_tests PRIVATE LSRENDER_PATH="$<TARGET_FILE:lsrender>"
                             DISPLAY_CALIBRATION="${PROJECT_SOURCE_DIR}/tests/data/display/visual.json")
  add_dependencies(lsrender_display_tests lsrender)
  gtest_discover_tests(lsrender_display_tests DISCOVERY_TIMEOUT 60 PROPERTIES ENVIRONMENT "MESA_SHADER_CACHE_DISABLE=true")
  # The panel's fullscreen window under Xvfb, grabbed and compared with the headless panel.
  add_test(NAME runtime.display_window
           COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/display_window_test.sh $<TARGET_FILE:lsrender>
                   ${PROJECT_SOURCE_DIR}/tests/data/display)
  set_tests_properties(runtime.display_window PROPERTIES SKIP_RETURN_CODE 77 TIMEOUT 300)
endif()

# The refocus benchmark still builds and runs (one frame; it asserts nothing about speed).
if(TARGET refocus_bench AND TARGET lsfield)
  add_test(NAME runtime.refocus_bench_runs
           COMMAND refocus_bench ${CMAKE_CURRENT_BINARY_DIR}/examples/refocus/data/cards.lsf --size 64x64 --samples 1,2
                   --frames 1 --rounds 1)
  set_tests_properties(runtime.refocus_bench_runs PROPERTIES FIXTURES_REQUIRED runtime_examples
                       ENVIRONMENT "MESA_SHADER_CACHE_DISABLE=true")
endif()

# The shapes benchmark: each LightShop program draws the image of its hand-written counterpart
# (PSNR >= 50 dB, not empty; exit 1 otherwise), a threshold no pair can meet is reported as a
# mismatch, and the timed path runs (tiny, one process pair; nothing timed is asserted).
if(TARGET shapes_bench AND TARGET lsfield)
  add_test(NAME runtime.shapes_bench_images_agree
           COMMAND shapes_bench ${CMAKE_CURRENT_BINARY_DIR}/examples --size 16x16 --check-only)
  add_test(NAME runtime.shapes_bench_reports_mismatch
           COMMAND shapes_bench ${CMAKE_CURRENT_BINARY_DIR}/examples --shapes ray-table --size 16x16 --check-only
                   --min-psnr 1000)
  add_test(NAME runtime.shapes_bench_runs
           COMMAND shapes_bench ${CMAKE_CURRENT_BINARY_DIR}/examples --shapes int-loop --size 16x16 --samples 1,2
                   --pairs 1 --frames 1)
  set_tests_properties(runtime.shapes_bench_images_agree runtime.shapes_bench_reports_mismatch
                       runtime.shapes_bench_runs PROPERTIES
                       FIXTURES_REQUIRED runtime_examples ENVIRONMENT "MESA_SHADER_CACHE_DISABLE=true")
  set_tests_properties(runtime.shapes_bench_reports_mismatch PROPERTIES
                       PASS_REGULAR_EXPRESSION "ray-table .*NOT THE SAME IMAGE")
endif()

# Depth in programs (LiSampleDepth, LiOverByDepth, R0008) and out of lsrender (--focus-at, --aov
# depth, --rgbd), against synth's exact depth (docs/depth.md).
if(TARGET lsrender AND TARGET lsfield)
  add_executable(depth_lang_tests depth_lang_test.cpp)
  target_link_libraries(depth_lang_tests PRIVATE lightshop_runtime lightshop_test_support lightshop_warnings OpenGL::EGL
                        OpenImageIO::OpenImageIO GTest::gtest_main)
  target_compile_definitions(depth_lang_tests PRIVATE LSRENDER_PATH="$<TARGET_FILE:lsrender>" LSFIELD_PATH="$<TARGET_FILE:lsfield>"
                             EXAMPLES_SOURCE_DIR="${PROJECT_SOURCE_DIR}/examples")
  add_dependencies(depth_lang_tests lsrender lsfield)
  gtest_discover_tests(depth_lang_tests DISCOVERY_TIMEOUT 60 PROPERTIES ENVIRONMENT "MESA_SHADER_CACHE_DISABLE=true")
endif()
