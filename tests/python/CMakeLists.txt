# The Python package's tests: pytest in a virtual environment where `pip install .` installed the
# package over this build's extension module (install.sh, a fixture).
if(NOT TARGET _lightshop)
  return()
endif()
add_test(NAME python.install
         COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/install.sh ${CMAKE_BINARY_DIR} ${LIGHTSHOP_PYTHON_EXECUTABLE})
set_tests_properties(python.install PROPERTIES FIXTURES_SETUP python_env RESOURCE_LOCK python_venv)
add_test(NAME python.pytest
         COMMAND ${CMAKE_BINARY_DIR}/python-venv/bin/python -m pytest -q -p no:cacheprovider ${CMAKE_CURRENT_SOURCE_DIR})
set_tests_properties(python.pytest PROPERTIES FIXTURES_REQUIRED python_env RESOURCE_LOCK python_venv
                     ENVIRONMENT "MESA_SHADER_CACHE_DISABLE=true;LIGHTSHOP_LSC=$<TARGET_FILE:lsc>;LIGHTSHOP_LSRENDER=$<TARGET_FILE:lsrender>")
