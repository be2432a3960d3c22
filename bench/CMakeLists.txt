# Benchmarks print figures; they assert nothing (docs/architecture.md, "Testing"). Results: docs/performance.md.

# Runtime: compiled refocusing against a hand-written GLSL refocus shader (bench/refocus_bench.cpp).
if(TARGET lightshop_runtime)
  add_executable(refocus_bench refocus_bench.cpp)
  target_link_libraries(refocus_bench PRIVATE lightshop_runtime lightshop_warnings)
endif()

# Other program shapes (integer loops, LiOver, a matrix warp, a ray table) against hand-written GLSL
# on the same data and texels (bench/shapes_bench.cpp, the programs in bench/shapes/).
if(TARGET lightshop_runtime)
  add_executable(shapes_bench shapes_bench.cpp)
  target_compile_definitions(shapes_bench PRIVATE LIGHTSHOP_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
  target_link_libraries(shapes_bench PRIVATE lightshop_runtime lightshop_warnings)
endif()

# Start-up: the HCI scene's first image, whole processes and where the time goes (bench/startup_bench.cpp).
if(TARGET lightshop_runtime AND TARGET lsrender AND TARGET lsfield)
  add_executable(startup_bench startup_bench.cpp)
  target_compile_definitions(startup_bench PRIVATE LIGHTSHOP_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
                             LSRENDER_EXE="$<TARGET_FILE:lsrender>" LSFIELD_EXE="$<TARGET_FILE:lsfield>")
  target_link_libraries(startup_bench PRIVATE lightshop_runtime lightshop_warnings)
  add_dependencies(startup_bench lsrender lsfield)
endif()

# The complexity budget's weights against the driver's memory and compile time (bench/budget_bench.cpp).
if(TARGET lightshop_runtime)
  add_executable(budget_bench budget_bench.cpp)
  target_link_libraries(budget_bench PRIVATE lightshop_runtime lightshop_warnings)
endif()

# Compiler: throughput on a generated 10 000-line program, and lsc against glslangValidator.
add_executable(compiler_bench compiler_bench.cpp)
target_compile_definitions(compiler_bench PRIVATE LIGHTSHOP_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
target_link_libraries(compiler_bench PRIVATE lightshop_compiler lightshop_warnings)

# Light-field data (bench/lightfield.cmake).
include(${CMAKE_CURRENT_SOURCE_DIR}/lightfield.cmake)

# The playground's compile, natively: web/wasm/api.cpp's ls_compile (bench/web_bench.mjs runs it
# beside the WebAssembly build for the wasm/native ratio).
# (api.cpp's click-to-focus calls the runtime's CameraDepth::focal_distance.)
if(TARGET lightshop_runtime AND TARGET lightshop_ide)
  add_executable(web_compile_bench web_compile_bench.cpp ${PROJECT_SOURCE_DIR}/web/wasm/api.cpp)
  # api.h: the functions as web/wasm/exports.def declares them, and their shapes (api_shape.def).
  target_include_directories(web_compile_bench PRIVATE ${PROJECT_SOURCE_DIR}/web/wasm)
  target_link_libraries(web_compile_bench PRIVATE lightshop_ide lightshop_lsp_protocol lightshop_scene
                        lightshop_compiler lightshop_lightfield lightshop_runtime nlohmann_json::nlohmann_json
                        lightshop_warnings)
endif()

# The live window: UI overhead, keystroke to image, fps in the window (bench/live_bench.cpp).
if(TARGET lightshop_live_ui)
  add_executable(live_bench live_bench.cpp)
  target_link_libraries(live_bench PRIVATE lightshop_live_ui lightshop_warnings)
endif()

# The driver's compile: each example's first frame with Mesa's shader cache off, against the
# hand-written refocus shader (bench/compile_bench.cpp).
if(TARGET lightshop_runtime)
  add_executable(compile_bench compile_bench.cpp)
  target_link_libraries(compile_bench PRIVATE lightshop_runtime lightshop_warnings)
endif()
