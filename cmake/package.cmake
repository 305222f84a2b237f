# cpack (run in the build folder, after the build): adrc_<version>_<arch>.deb
# of what cmake/install.cmake installs, under /usr. tests/consumer/deb-check
# installs it, runs it and builds a consumer against it.
#
# Depends: the CLI's shared libraries (dpkg-shlibdeps on bin/adrc: libslicot0,
# liblapack3, libnlopt0, libmuparser2v5, libfmt9, libtomlplusplus3, libc6,
# libstdc++6, ...), gnuplot for the figures, and, for a consumer of the
# headers and the static libraries, the -dev packages that own the headers
# they include (dpkg -S: Eigen, Boost.Odeint, nlohmann-json) and the
# libraries and CMake packages their link lines name. deb-check compares this
# list with what a consumer's build actually reads.
set(CPACK_GENERATOR DEB)
set(CPACK_PACKAGE_NAME adrc)
set(CPACK_PACKAGE_VERSION ${PROJECT_VERSION})
set(CPACK_PACKAGE_VENDOR "adrc")
set(CPACK_PACKAGE_CONTACT "adrc maintainers")
set(CPACK_PACKAGE_DESCRIPTION_SUMMARY
    "Active Disturbance Rejection Control: design, simulation and a runtime controller")
# The summary is the Description's first line; cpack indents the rest.
set(CPACK_DEBIAN_PACKAGE_DESCRIPTION "The error-based ADRC with the disturbance compensator of Kang, Paek
and Rim (2022): the adrc command-line tool (design, run, analyze, sweep,
robust, tune, pareto, reproduce), the C++ headers and static libraries with
their CMake package (find_package(adrc)), and the header-only C++14 runtime
controller (adrc::core, pkg-config adrc-core).")
set(CPACK_PACKAGING_INSTALL_PREFIX /usr)
set(CPACK_DEBIAN_FILE_NAME DEB-DEFAULT)
set(CPACK_DEBIAN_PACKAGE_SECTION science)
set(CPACK_DEBIAN_PACKAGE_SHLIBDEPS ON)
set(CPACK_STRIP_FILES ON)  # bin/adrc (cmake --install --strip leaves static libraries alone)

set(_adrc_deb_depends "gnuplot-nox | gnuplot" fonts-dejavu-core
    libeigen3-dev libboost-dev nlohmann-json3-dev libfmt-dev libtomlplusplus-dev libnlopt-dev)
if(ADRC_WITH_SLICOT)
  # Any LAPACK and BLAS that Debian's alternatives offer (reference, ATLAS, OpenBLAS):
  # FindLAPACK takes the one installed.
  list(APPEND _adrc_deb_depends libslicot-dev "liblapack-dev | liblapack.so" "libblas-dev | libblas.so")
endif()
if(ADRC_WITH_MUPARSER)
  list(APPEND _adrc_deb_depends libmuparser-dev pkg-config)
endif()
list(JOIN _adrc_deb_depends ", " CPACK_DEBIAN_PACKAGE_DEPENDS)

include(CPack)
