# Benchmarks print figures; they assert nothing (docs/architecture.md, "Testing"). Results: docs/performance.md.

# Runtime: compiled refocusing against a hand-written GLSL refocus shader (bench/refocus_bench.cpp).
if(TARGET lightshop_runtime AND EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/refocus_bench.cpp)
  add_executable(refocus_bench refocus_bench.cpp)
  target_link_libraries(refocus_bench PRIVATE lightshop_runtime lightshop_warnings)
endif()

# Compiler: throughput on a generated 10 000-line program, and lsc against glslangValidator.
add_executable(compiler_bench compiler_bench.cpp)
target_compile_definitions(compiler_bench PRIVATE LIGHTSHOP_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
target_link_libraries(compiler_bench PRIVATE lightshop_compiler lightshop_warnings)

# Light-field data (bench/lightfield.cmake).
include(${CMAKE_CURRENT_SOURCE_DIR}/lightfield.cmake)
