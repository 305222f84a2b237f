# What a release ships states one version, and each CLI command has its man
# page (issue 28): tests/release/*.py, /usr/bin/python3 with Debian's modules.
set(_adrc_release_args --version ${PROJECT_VERSION} --source ${PROJECT_SOURCE_DIR} --adrc $<TARGET_FILE:adrc>)
if(ADRC_EMBEDDED_CHECKS)  # the zip is built (in ALL) only then
  list(APPEND _adrc_release_args --zip ${ADRC_ARDUINO_ZIP})
endif()
if(TARGET man_pages)
  list(APPEND _adrc_release_args --man-dir ${ADRC_MAN_DIR})
endif()
# An ASan-instrumented extension needs libasan preloaded (tests/python skips it too).
if(TARGET _adrc AND NOT ADRC_SANITIZE)
  list(APPEND _adrc_release_args --python-dir ${PROJECT_BINARY_DIR}/python)
endif()
add_test(NAME Release.VersionAgrees
  COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/version_test.py ${_adrc_release_args})
set_tests_properties(Release.VersionAgrees PROPERTIES ENVIRONMENT "PYTHONDONTWRITEBYTECODE=1;MPLBACKEND=Agg")

add_test(NAME Release.ManPages
  COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/man_test.py $<TARGET_FILE:adrc> ${ADRC_MAN_DIR}
          ${PROJECT_VERSION})
