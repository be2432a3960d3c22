# Each component's tests live in their own folder; data-driven suites read files beside them.
set(test_dirs compiler scene lsp)
if(LIGHTSHOP_WITH_RUNTIME)
  list(APPEND test_dirs lightfield runtime live farm web python host interp difftest)
endif()
add_subdirectory(common)
foreach(dir ${test_dirs})
  if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/${dir}/CMakeLists.txt)
    add_subdirectory(${dir})
  endif()
endforeach()

# The C++ sources follow .clang-format (files still on .clang-format-pending excepted).
add_test(NAME format.clang_format COMMAND ${PROJECT_SOURCE_DIR}/scripts/check-format.sh)
