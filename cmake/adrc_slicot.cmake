# adrc::slicot: SLICOT's library (Debian: libslicot-dev), linked by adrc::design
# when ADRC_WITH_SLICOT is ON. Included by CMakeLists.txt and, installed beside
# it, by adrcConfig.cmake, so the build and a consumer find it the same way.
if(NOT TARGET adrc::slicot)
  find_library(ADRC_SLICOT_LIBRARY NAMES slicot DOC "SLICOT (Debian: libslicot-dev)")
  if(ADRC_SLICOT_LIBRARY)
    add_library(adrc::slicot UNKNOWN IMPORTED)
    set_target_properties(adrc::slicot PROPERTIES IMPORTED_LOCATION "${ADRC_SLICOT_LIBRARY}")
  endif()
endif()
