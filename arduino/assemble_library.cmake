# Assembles the installable Arduino library "adrc" (the standard 1.5 layout:
# library.properties, keywords.txt, src/, examples/) from this folder and the
# runtime core in include/adrc/core, so the core exists once in the repository
# and the library that is compiled and shipped is exactly it.
#
#   cmake -DOUT=<dir>/adrc [-DIWP_GAINS=iwp_gains.h] [-DCASE_STUDY_GAINS=case_study_gains.h]
#         -P arduino/assemble_library.cmake
#
# The gains headers come from `adrc design ... --emit-header` (docs/embedded.md
# gives the commands); each is copied next to its example sketch. Copy or zip
# OUT into your Arduino sketchbook's libraries/ folder.
if(NOT OUT)
  message(FATAL_ERROR "assemble_library.cmake: set -DOUT=<directory for the library>")
endif()
get_filename_component(here "${CMAKE_CURRENT_LIST_DIR}" ABSOLUTE)
get_filename_component(root "${here}/.." ABSOLUTE)

file(REMOVE_RECURSE "${OUT}")
file(COPY "${here}/adrc/" DESTINATION "${OUT}")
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
message(STATUS "Arduino library assembled in ${OUT}")
