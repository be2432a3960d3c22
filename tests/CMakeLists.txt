# Each component's tests live in their own folder; data-driven suites read files beside them.
set(test_dirs compiler scene lsp)
if(LIGHTSHOP_WITH_RUNTIME)
  list(APPEND test_dirs modes lightfield runtime live farm web python host interp difftest lsl_library)
endif()
add_subdirectory(common)
foreach(dir ${test_dirs})
  add_subdirectory(${dir})
endforeach()

# Every C++ source follows .clang-format.
add_test(NAME format.clang_format COMMAND ${PROJECT_SOURCE_DIR}/scripts/check-format.sh)
