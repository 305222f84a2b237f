# Each CLI command has its man page (issue 28): tests/release/*.py,
# /usr/bin/python3 with Debian's modules.
add_test(NAME Release.ManPages
  COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/man_test.py $<TARGET_FILE:adrc> ${ADRC_MAN_DIR}
          ${PROJECT_VERSION})
