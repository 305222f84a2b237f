# Assembles the installable Arduino library "adrc" (the Library Manager's 1.5
# layout: library.properties, keywords.txt, src/, examples/<name>/<name>.ino,
# and PlatformIO's library.json) from this folder and the runtime core in
# include/adrc/core, so the core exists once in the repository and the library
# that is compiled and shipped is exactly it.
#
#   cmake -DOUT=<dir>/adrc [-DVERSION=x.y.z] [-DURL=<home page>] [-DZIP=<file>.zip]
#         [-DIWP_GAINS=iwp_gains.h] [-DCASE_STUDY_GAINS=case_study_gains.h]
#         -P arduino/assemble_library.cmake
#
# library.properties and library.json are made from their .in templates with
# VERSION (default: the project(adrc VERSION ...) line of the top-level
# CMakeLists.txt, the one place the version is set) and URL (library.properties'
# url: the Arduino IDE 1.8 refuses a library without the key; empty unless the
# project() line gives a HOMEPAGE_URL). The gains headers come
# from `adrc design ... --emit-header` (docs/embedded.md gives the commands);
# each is copied next to its example sketch. ZIP: also pack OUT, as the folder
# <name of OUT>/ at the zip's root, into that file (every entry with one fixed
# time stamp, so a rebuild changes no date). Copy OUT into your
# Arduino sketchbook's libraries/ folder, or add the zip in the IDE (Sketch →
# Include Library → Add .ZIP Library).
if(NOT OUT)
  message(FATAL_ERROR "assemble_library.cmake: set -DOUT=<directory for the library>")
endif()
get_filename_component(here "${CMAKE_CURRENT_LIST_DIR}" ABSOLUTE)
get_filename_component(root "${here}/.." ABSOLUTE)
get_filename_component(OUT "${OUT}" ABSOLUTE)

if(NOT VERSION)
  file(STRINGS "${root}/CMakeLists.txt" line REGEX "^project\\(adrc VERSION [^ )]+" LIMIT_COUNT 1)
  if(NOT line MATCHES "^project\\(adrc VERSION ([^ )]+)")
    message(FATAL_ERROR "assemble_library.cmake: no 'project(adrc VERSION x.y.z' line in ${root}/CMakeLists.txt; "
                        "set -DVERSION=x.y.z")
  endif()
  set(VERSION "${CMAKE_MATCH_1}")
endif()
# The Library Manager wants a semantic version (MAJOR.MINOR.PATCH).
if(NOT VERSION MATCHES "^[0-9]+\\.[0-9]+\\.[0-9]+$")
  message(FATAL_ERROR "assemble_library.cmake: VERSION = \"${VERSION}\" is not MAJOR.MINOR.PATCH")
endif()

if(NOT DEFINED URL)
  set(URL "")
endif()

file(REMOVE_RECURSE "${OUT}")
file(COPY "${here}/adrc/" DESTINATION "${OUT}" PATTERN "*.in" EXCLUDE)
foreach(manifest library.properties library.json)
  if(NOT EXISTS "${here}/adrc/${manifest}.in")
    message(FATAL_ERROR "assemble_library.cmake: no template ${here}/adrc/${manifest}.in")
  endif()
  configure_file("${here}/adrc/${manifest}.in" "${OUT}/${manifest}" @ONLY)
endforeach()
file(GLOB core_headers "${root}/include/adrc/core/*.hpp")
if(NOT core_headers)
  message(FATAL_ERROR "assemble_library.cmake: no core headers in ${root}/include/adrc/core")
endif()
file(COPY ${core_headers} DESTINATION "${OUT}/src/adrc/core")

foreach(pair "IWP_GAINS;iwp/iwp_gains.h" "CASE_STUDY_GAINS;case_study/case_study_gains.h")
  list(GET pair 0 var)
  list(GET pair 1 dest)
  if(${var})
    if(NOT EXISTS "${${var}}")
      message(FATAL_ERROR "assemble_library.cmake: ${var} = ${${var}} does not exist")
    endif()
    configure_file("${${var}}" "${OUT}/examples/${dest}" COPYONLY)
  endif()
endforeach()
message(STATUS "Arduino library ${VERSION} assembled in ${OUT}")

if(ZIP)
  get_filename_component(ZIP "${ZIP}" ABSOLUTE)
  get_filename_component(parent "${OUT}" DIRECTORY)
  get_filename_component(top "${OUT}" NAME)
  file(REMOVE "${ZIP}")
  # The folder itself (not a list of files): the zip then holds its directory
  # entries too, which some unzippers need to recreate the tree.
  execute_process(COMMAND "${CMAKE_COMMAND}" -E tar cf "${ZIP}" --format=zip "--mtime=2000-01-01 00:00:00 UTC" "${top}"
                  WORKING_DIRECTORY "${parent}" RESULT_VARIABLE rc)
  if(NOT rc EQUAL 0)
    message(FATAL_ERROR "assemble_library.cmake: cmake -E tar could not write ${ZIP} (${rc})")
  endif()
  message(STATUS "Arduino library zip: ${ZIP} (the folder ${top}/ at its root)")
endif()
