# Cross-checks against other tools (GNU Octave's control package). A missing
# tool makes the test skip (exit 77), not fail; .ci/install-deps installs them.
find_program(ADRC_PYTHON3_X NAMES python3 HINTS /usr/bin)
if(NOT ADRC_PYTHON3_X OR ADRC_SANITIZE)
  return()  # the sanitizer build runs the same binary's logic; 50 s of Octave once is enough
endif()
add_test(NAME Octave.LoopAnalysis
  COMMAND ${ADRC_PYTHON3_X} ${CMAKE_CURRENT_SOURCE_DIR}/octave_loop_check.py
    $<TARGET_FILE:adrc> ${PROJECT_SOURCE_DIR} ${CMAKE_CURRENT_BINARY_DIR}/octave_loop)
set_tests_properties(Octave.LoopAnalysis PROPERTIES SKIP_RETURN_CODE 77 TIMEOUT 600)
