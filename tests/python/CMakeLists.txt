# The pytest suite of the Python package (tests/python/), as one CTest test.
# Added from tests/CMakeLists.txt only when the extension is built (not in
# sanitizer builds: an ASan-instrumented extension needs libasan preloaded).
execute_process(COMMAND ${ADRC_PYTHON} -c "import pytest, numpy, scipy, matplotlib"
                RESULT_VARIABLE _adrc_py_deps OUTPUT_QUIET ERROR_QUIET)
if(NOT _adrc_py_deps EQUAL 0)
  message(STATUS "adrc python tests: skipped (${ADRC_PYTHON} lacks pytest, numpy, scipy or matplotlib)")
  return()
endif()
add_test(NAME python.pytest
         COMMAND ${ADRC_PYTHON} -m pytest -q -p no:cacheprovider ${CMAKE_CURRENT_SOURCE_DIR}
         WORKING_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR})
set_tests_properties(python.pytest PROPERTIES
  ENVIRONMENT "PYTHONPATH=${PROJECT_BINARY_DIR}/python;ADRC_CLI=$<TARGET_FILE:adrc>;MPLBACKEND=Agg;PYTHONDONTWRITEBYTECODE=1"
  TIMEOUT 600)
