# Differential testing: a generator of random well-typed programs (no dependencies: text only)
# and `lsdiff`, which renders each with llvmpipe and with the reference interpreter.
add_library(lightshop_progen STATIC src/generator.cpp src/generate/expressions.cpp
  src/generate/numeric_expressions.cpp src/generate/statements.cpp)
target_include_directories(lightshop_progen PUBLIC include)
target_link_libraries(lightshop_progen PRIVATE lightshop_warnings)

# The test-case reducer (reduce.h): it walks the checked tree (its expressions' types and spans).
add_library(lightshop_reduce STATIC src/reduce.cpp)
target_include_directories(lightshop_reduce PUBLIC include)
target_link_libraries(lightshop_reduce PUBLIC lightshop_compiler PRIVATE lightshop_compiler_tree lightshop_warnings)

# llvmpipe in a worker process (gl_worker.h): a driver crash ends the worker, not the run.
add_library(lightshop_gl_worker STATIC src/gl_worker.cpp)
target_include_directories(lightshop_gl_worker PUBLIC include)
target_link_libraries(lightshop_gl_worker PUBLIC lightshop_runtime PRIVATE lightshop_warnings)

add_executable(lsdiff src/main.cpp)
target_link_libraries(lsdiff PRIVATE lightshop_progen lightshop_reduce lightshop_gl_worker lightshop_runtime lightshop_input lightshop_warnings)
