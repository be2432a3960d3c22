# Differential testing: seeded random programs, llvmpipe against the reference interpreter
# (docs/debugging.md, "Differential testing"), in two halves so that both cores run one; and the
# reduced programs of past mismatches, replayed.
if(TARGET lsdiff)
  add_executable(difftest_reduce_test reduce_test.cpp)
  target_link_libraries(difftest_reduce_test PRIVATE lightshop_reduce lightshop_progen GTest::gtest_main lightshop_warnings)
  add_test(NAME difftest.reduce COMMAND difftest_reduce_test)
  add_executable(difftest_generator_limits_test generator_limits_test.cpp)
  target_link_libraries(difftest_generator_limits_test PRIVATE lightshop_progen lightshop_compiler GTest::gtest_main lightshop_warnings)
  add_test(NAME difftest.generator_limits COMMAND difftest_generator_limits_test)
  add_executable(difftest_gl_worker_test gl_worker_test.cpp)
  target_link_libraries(difftest_gl_worker_test PRIVATE lightshop_gl_worker GTest::gtest_main lightshop_warnings)
  add_test(NAME difftest.gl_worker COMMAND difftest_gl_worker_test)
  add_executable(difftest_lsdiff_cli_test lsdiff_cli_test.cpp)
  target_link_libraries(difftest_lsdiff_cli_test PRIVATE lightshop_test_support GTest::gtest_main lightshop_warnings)
  target_compile_definitions(difftest_lsdiff_cli_test PRIVATE LSDIFF_PATH="$<TARGET_FILE:lsdiff>")
  add_dependencies(difftest_lsdiff_cli_test lsdiff)
  add_test(NAME difftest.lsdiff_cli COMMAND difftest_lsdiff_cli_test)
  foreach(half 0 1)
    math(EXPR first "1 + ${half} * 250")
    add_test(NAME difftest.seeded_${half}
             COMMAND lsdiff --seed ${first} --count 250 --size 8x8 -q
                     --reduce ${CMAKE_BINARY_DIR}/difftest-reduced --reduce-trials 400)
    set_tests_properties(difftest.seeded_${half} PROPERTIES ENVIRONMENT "MESA_SHADER_CACHE_DISABLE=true" TIMEOUT 600)
  endforeach()
  file(GLOB regressions CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/regressions/*.lsl)
  if(regressions)
    add_test(NAME difftest.regressions COMMAND lsdiff -q --no-reduce --replay ${regressions})
    set_tests_properties(difftest.regressions PROPERTIES ENVIRONMENT "MESA_SHADER_CACHE_DISABLE=true")
  endif()
  # The generator covers every construct and every library function over the seeded run.
  add_test(NAME difftest.coverage COMMAND lsdiff --seed 1 --count 500 --generate-only)
endif()
