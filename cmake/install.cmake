# cmake --install: the headers, the static libraries, the CLI, the docs and
# scenarios, the CMake package (find_package(adrc CONFIG): adrc::core,
# adrc::design, ...) with its version file, and adrc-core.pc for the core.
# Then cpack builds a .deb of the same tree (cmake/package.cmake).
# docs/install.md describes what a consumer gets.
include(CMakePackageConfigHelpers)

set(ADRC_INSTALL_CMAKEDIR ${CMAKE_INSTALL_LIBDIR}/cmake/adrc CACHE STRING
    "Where the CMake package goes, relative to the prefix")
set(ADRC_INSTALL_PKGCONFIGDIR ${CMAKE_INSTALL_LIBDIR}/pkgconfig CACHE STRING
    "Where adrc-core.pc goes, relative to the prefix")

# Installed names: adrc_design is adrc::design, as the build tree's aliases.
set(_adrc_libraries adrc_design adrc_sim adrc_scenario adrc_codegen adrc_studies adrc_report)
foreach(_t adrc_core ${_adrc_libraries})
  string(REGEX REPLACE "^adrc_" "" _name ${_t})
  set_target_properties(${_t} PROPERTIES EXPORT_NAME ${_name})
endforeach()

# Two export sets: COMPONENTS core loads only the header-only core, which
# needs none of the libraries' dependencies (firmware builds).
install(TARGETS adrc_core EXPORT adrc-core-targets)
install(TARGETS ${_adrc_libraries} EXPORT adrc-targets ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR})
install(TARGETS adrc RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
install(DIRECTORY ${PROJECT_SOURCE_DIR}/include/adrc DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})
install(EXPORT adrc-core-targets NAMESPACE adrc:: DESTINATION ${ADRC_INSTALL_CMAKEDIR})
install(EXPORT adrc-targets NAMESPACE adrc:: DESTINATION ${ADRC_INSTALL_CMAKEDIR})

configure_package_config_file(${PROJECT_SOURCE_DIR}/cmake/adrcConfig.cmake.in
  ${PROJECT_BINARY_DIR}/cmake/adrcConfig.cmake INSTALL_DESTINATION ${ADRC_INSTALL_CMAKEDIR})
# SameMinorVersion: while adrc is 0.x, a minor release (0.1 -> 0.2) may change
# the API (semantic versioning's rule for 0.y.z), and a patch release
# (0.1.0 -> 0.1.1) may not. find_package(adrc 0.1) accepts 0.1.z, z >= 0, and
# refuses 0.2. From 1.0 on, SameMajorVersion.
write_basic_package_version_file(${PROJECT_BINARY_DIR}/cmake/adrcConfigVersion.cmake
  VERSION ${PROJECT_VERSION} COMPATIBILITY SameMinorVersion)
install(FILES ${PROJECT_BINARY_DIR}/cmake/adrcConfig.cmake ${PROJECT_BINARY_DIR}/cmake/adrcConfigVersion.cmake
        ${PROJECT_SOURCE_DIR}/cmake/adrc_slicot.cmake DESTINATION ${ADRC_INSTALL_CMAKEDIR})

# adrc-core.pc: relocatable (its prefix is relative to ${pcfiledir}).
file(RELATIVE_PATH ADRC_PC_TO_PREFIX /prefix/${ADRC_INSTALL_PKGCONFIGDIR} /prefix)
string(REGEX REPLACE "/$" "" ADRC_PC_TO_PREFIX "${ADRC_PC_TO_PREFIX}")
configure_file(${PROJECT_SOURCE_DIR}/cmake/adrc-core.pc.in ${PROJECT_BINARY_DIR}/cmake/adrc-core.pc @ONLY)
install(FILES ${PROJECT_BINARY_DIR}/cmake/adrc-core.pc DESTINATION ${ADRC_INSTALL_PKGCONFIGDIR})

# The documentation and the shipped scenarios (docs/ links scenarios/ by
# relative path), under share/doc/adrc.
install(FILES ${PROJECT_SOURCE_DIR}/README.md ${PROJECT_SOURCE_DIR}/CHANGELOG.md DESTINATION ${CMAKE_INSTALL_DOCDIR})
install(DIRECTORY ${PROJECT_SOURCE_DIR}/docs/ DESTINATION ${CMAKE_INSTALL_DOCDIR}/docs
        FILES_MATCHING PATTERN "*.md" PATTERN "*.png")
install(DIRECTORY ${PROJECT_SOURCE_DIR}/scenarios DESTINATION ${CMAKE_INSTALL_DOCDIR})


include(${PROJECT_SOURCE_DIR}/cmake/package.cmake)  # cpack: the .deb of this tree
