# A real single-node Slurm cluster renders a sequence as a job array (docs/farm.md). Needs root and
# Debian's slurm-wlm and munge (scripts/install-deps.sh); skips with a message otherwise.
if(TARGET lsrender)
  find_package(Python3 REQUIRED COMPONENTS Interpreter)
  add_test(NAME farm.slurm_array
           COMMAND Python3::Interpreter ${CMAKE_CURRENT_SOURCE_DIR}/slurm_test.py --lsrender $<TARGET_FILE:lsrender>
                   --scripts ${PROJECT_SOURCE_DIR}/scripts/slurm)
  set_tests_properties(farm.slurm_array PROPERTIES SKIP_RETURN_CODE 77 TIMEOUT 300 LABELS "farm"
                       ENVIRONMENT "MESA_SHADER_CACHE_DISABLE=true")
endif()
