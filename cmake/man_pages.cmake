# A man page per CLI command (issue 28): adrc(1) and adrc-<command>(1) for each
# command `adrc --help` lists, made by help2man from the CLI's own --help and
# --version (cmake/man_pages.sh), in build/<preset>/man/, and installed into
# ${CMAKE_INSTALL_MANDIR}/man1. Included from the top-level CMakeLists.txt after
# apps/adrc. Target man_pages (in ALL); tests/release/man_test.py checks them.
# Without help2man (Debian's help2man; .ci/install-deps) there are no pages,
# and with ADRC_BUILD_TESTS that is an error, as any missing test tool is.
include(GNUInstallDirs)
find_program(HELP2MAN help2man)
if(NOT HELP2MAN)
  if(ADRC_BUILD_TESTS)
    message(FATAL_ERROR "help2man not found: the man pages and their test need it (.ci/install-deps installs it; "
                        "or configure with -DADRC_BUILD_TESTS=OFF)")
  endif()
  message(STATUS "help2man not found: no man pages")
  return()
endif()
set(ADRC_MAN_DIR ${PROJECT_BINARY_DIR}/man)
# The pages are remade whenever adrc is relinked (a command, an option or a
# description may have changed); the set of pages is only known then, so the
# one output named is adrc.1 and the script removes pages of gone commands.
add_custom_command(OUTPUT ${ADRC_MAN_DIR}/adrc.1
  COMMAND sh ${PROJECT_SOURCE_DIR}/cmake/man_pages.sh $<TARGET_FILE:adrc> ${HELP2MAN} ${ADRC_MAN_DIR}
  DEPENDS adrc ${PROJECT_SOURCE_DIR}/cmake/man_pages.sh
  COMMENT "Man pages of adrc and its commands (help2man)" VERBATIM)
add_custom_target(man_pages ALL DEPENDS ${ADRC_MAN_DIR}/adrc.1)
if(ADRC_INSTALL)  # also into the .deb (cmake/install.cmake)
  install(DIRECTORY ${ADRC_MAN_DIR}/ DESTINATION ${CMAKE_INSTALL_MANDIR}/man1 FILES_MATCHING PATTERN "*.1")
endif()
