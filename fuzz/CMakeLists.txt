# Fuzzing. With -DLIGHTSHOP_FUZZ=ON and clang (CC=clang CXX=clang++), each NAME_fuzzer is a
# libFuzzer binary (scripts/fuzz.sh runs them):
#   compile   any bytes through the whole compiler          corpus/compile
#   lsf       any bytes as a packed light field (.lsf)      corpus/lsf
#   manifest  any bytes as lightfield.toml                  corpus/manifest
#   scene     any bytes as a scene file                     corpus/scene
#   lsp       any bytes as the language server's stdin      corpus/lsp
#   trace     a program and a pixel as lightshop/tracePixel corpus/trace
#   cpu       a scene and a program on the CPU backend      corpus/cpu
# In every test build, NAME_fuzz_replay runs the committed corpus as the test fuzz.NAME.
set(LIGHTSHOP_FUZZ_TARGETS compile:lightshop_compiler scene:lightshop_scene
    lsp:lightshop_lsp_server)
if(TARGET lightshop_lightfield)
  list(APPEND LIGHTSHOP_FUZZ_TARGETS lsf:lightshop_lightfield manifest:lightshop_lightfield)
endif()
# The interpreter's entry points: only where the runtime is built.
if(TARGET lightshop_lsp_tracer)
  list(APPEND LIGHTSHOP_FUZZ_TARGETS trace:lightshop_lsp_tracer)
endif()
if(TARGET lightshop_runtime)
  list(APPEND LIGHTSHOP_FUZZ_TARGETS cpu:lightshop_runtime)
endif()
foreach(entry ${LIGHTSHOP_FUZZ_TARGETS})
  string(REPLACE ":" ";" parts ${entry})
  list(GET parts 0 name)
  list(GET parts 1 library)
  if(NOT TARGET ${library})
    continue()
  endif()
  if(LIGHTSHOP_FUZZ)
    add_executable(${name}_fuzzer ${name}_fuzzer.cpp)
    target_link_options(${name}_fuzzer PRIVATE -fsanitize=fuzzer)
    target_link_libraries(${name}_fuzzer PRIVATE ${library})
  endif()
  if(LIGHTSHOP_BUILD_TESTS)
    add_executable(${name}_fuzz_replay ${name}_fuzzer.cpp replay_main.cpp)
    target_link_libraries(${name}_fuzz_replay PRIVATE ${library} lightshop_warnings)
    set(inputs ${CMAKE_CURRENT_SOURCE_DIR}/corpus/${name})
    if(name STREQUAL "compile")
      list(APPEND inputs ${PROJECT_SOURCE_DIR}/tests/compiler/golden ${PROJECT_SOURCE_DIR}/tests/compiler/fail)
    endif()
    add_test(NAME fuzz.${name} COMMAND ${name}_fuzz_replay ${inputs})
    set_tests_properties(fuzz.${name} PROPERTIES LABELS "fuzz")
  endif()
endforeach()
