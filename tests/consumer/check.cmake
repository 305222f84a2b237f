# One way into adrc, checked from outside (cmake -P; CTest Consumer.*,
# tests/consumer/CMakeLists.txt; tests/consumer/deb-check): the consumer
# project of project/ configured, built and run, each step timed.
#
#   -DMODE=package        cmake --install BUILD_DIR into WORK/prefix, then find_package;
#                         also the version file's rules and adrc-core.pc
#   -DMODE=installed      find_package of what is installed already (PREFIX, the .deb's /usr)
#   -DMODE=subdirectory   add_subdirectory(SOURCE_DIR)
#   -DMODE=fetchcontent   FetchContent of an archive of SOURCE_DIR's files (git ls-files)
# and SOURCE_DIR, WORK, GENERATOR, CXX (the C++ compiler), LAUNCHER (the
# compiler launcher, e.g. ccache, or empty), BUILD_TYPE, BUILD_DIR (package),
# PREFIX (installed), VERSION (adrc's, package: its version file's rules).
cmake_minimum_required(VERSION 3.25)
foreach(var MODE SOURCE_DIR WORK GENERATOR CXX BUILD_TYPE)
  if(NOT DEFINED ${var} OR "${${var}}" STREQUAL "")
    message(FATAL_ERROR "check.cmake: -D${var}=... is required")
  endif()
endforeach()

string(TIMESTAMP _t0 "%s")
set(_last ${_t0})
function(step name)  # step NAME COMMAND...: runs it, stops on failure, prints its time
  execute_process(COMMAND ${ARGN} RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE out)
  string(TIMESTAMP now "%s")
  math(EXPR dt "${now} - ${_last}")
  set(_last ${now} PARENT_SCOPE)
  if(NOT rc EQUAL 0)
    message("${out}")
    message(FATAL_ERROR "consumer ${MODE}: ${name} failed (${rc}) after ${dt} s")
  endif()
  message(STATUS "consumer ${MODE}: ${name}: ${dt} s")
  set(step_output "${out}" PARENT_SCOPE)
endfunction()

file(REMOVE_RECURSE ${WORK})
file(MAKE_DIRECTORY ${WORK})
set(project ${CMAKE_CURRENT_LIST_DIR}/project)
set(_consumer_mode ${MODE})
if(MODE STREQUAL "installed")
  set(_consumer_mode package)
endif()
set(args -G ${GENERATOR} -DCMAKE_BUILD_TYPE=${BUILD_TYPE} -DCMAKE_CXX_COMPILER=${CXX}
    -DADRC_CONSUMER_MODE=${_consumer_mode})
if(LAUNCHER)
  list(APPEND args -DCMAKE_CXX_COMPILER_LAUNCHER=${LAUNCHER} -DCMAKE_C_COMPILER_LAUNCHER=${LAUNCHER})
endif()

if(MODE STREQUAL "package" OR MODE STREQUAL "installed")
  if(MODE STREQUAL "package")
    set(PREFIX ${WORK}/prefix)
    step("cmake --install" ${CMAKE_COMMAND} --install ${BUILD_DIR} --prefix ${PREFIX})
    list(APPEND args -DCMAKE_PREFIX_PATH=${PREFIX})
  endif()
  # lib/ or Debian's lib/<multiarch>/ (GNUInstallDirs with the prefix /usr)
  file(GLOB _config ${PREFIX}/lib/cmake/adrc/adrcConfig.cmake ${PREFIX}/lib/*/cmake/adrc/adrcConfig.cmake)
  file(GLOB _pc ${PREFIX}/lib/pkgconfig/adrc-core.pc ${PREFIX}/lib/*/pkgconfig/adrc-core.pc)
  if(NOT _config OR NOT _pc)
    message(FATAL_ERROR "consumer ${MODE}: no lib/cmake/adrc/adrcConfig.cmake or lib/pkgconfig/adrc-core.pc "
                        "under ${PREFIX}")
  endif()
  list(GET _config 0 _config)
  list(GET _pc 0 _pc)
  get_filename_component(_config_dir ${_config} DIRECTORY)
  list(APPEND args -DADRC_CONSUMER_LIBRARIES=ON -DADRC_CONSUMER_EXPECT_DIR=${_config_dir})

  if(DEFINED VERSION)  # SameMinorVersion (cmake/install.cmake): same major.minor, patch >= the one asked for
    string(REPLACE "." ";" _v ${VERSION})
    list(GET _v 0 _major)
    list(GET _v 1 _minor)
    list(GET _v 2 _patch)
    math(EXPR _next_minor "${_minor} + 1")
    math(EXPR _next_major "${_major} + 1")
    math(EXPR _next_patch "${_patch} + 1")
    foreach(_case "${_major}.${_minor}=TRUE" "${VERSION}=TRUE" "${_major}=FALSE" "${_major}.${_next_minor}=FALSE"
                  "${_next_major}.${_minor}=FALSE" "${_major}.${_minor}.${_next_patch}=FALSE")
      string(REPLACE "=" ";" _kv ${_case})
      list(GET _kv 0 PACKAGE_FIND_VERSION)
      list(GET _kv 1 _want)
      string(REPLACE "." ";" _parts ${PACKAGE_FIND_VERSION})
      list(LENGTH _parts PACKAGE_FIND_VERSION_COUNT)
      list(APPEND _parts 0 0)
      list(GET _parts 0 PACKAGE_FIND_VERSION_MAJOR)
      list(GET _parts 1 PACKAGE_FIND_VERSION_MINOR)
      list(GET _parts 2 PACKAGE_FIND_VERSION_PATCH)
      unset(PACKAGE_VERSION_COMPATIBLE)
      set(CMAKE_SIZEOF_VOID_P 8)
      include(${_config_dir}/adrcConfigVersion.cmake)
      set(_got FALSE)
      if(PACKAGE_VERSION_COMPATIBLE)
        set(_got TRUE)
      endif()
      if(NOT _got STREQUAL _want)
        message(FATAL_ERROR "consumer ${MODE}: adrc ${VERSION} asked for as ${PACKAGE_FIND_VERSION}: compatible "
                            "${_got}, expected ${_want} (SameMinorVersion)")
      endif()
    endforeach()
    message(STATUS "consumer ${MODE}: the version file accepts ${_major}.${_minor}.z (z >= ${_patch}) only")
  endif()

  # adrc-core.pc: the core compiled with nothing but pkg-config's flags.
  find_program(PKG_CONFIG NAMES pkg-config pkgconf)
  if(PKG_CONFIG)
    set(_env "")
    if(MODE STREQUAL "package")  # installed: pkg-config's own search path must find it
      get_filename_component(_pc_dir ${_pc} DIRECTORY)
      set(_env PKG_CONFIG_PATH=${_pc_dir})
    endif()
    step("pkg-config --cflags adrc-core" ${CMAKE_COMMAND} -E env ${_env} ${PKG_CONFIG} --cflags adrc-core)
    string(STRIP "${step_output}" _cflags)
    separate_arguments(_cflags UNIX_COMMAND "${_cflags}")
    step("c++ -std=c++14 $(pkg-config --cflags adrc-core)" ${CXX} -std=c++14 -Wall -Wextra -Werror ${_cflags}
         ${project}/core_step.cpp -o ${WORK}/core_step_pkgconfig)
    step("core_step (pkg-config)" ${WORK}/core_step_pkgconfig)
  else()
    message(STATUS "consumer ${MODE}: pkg-config not found: adrc-core.pc not checked")
  endif()
elseif(MODE STREQUAL "subdirectory")
  # The parent build's flags (-Werror is off by default in a subproject; the
  # parent builds position-independent code for the Python module), so
  # that ccache serves the objects the parent compiled from the same sources.
  list(APPEND args -DADRC_CONSUMER_SOURCE=${SOURCE_DIR} -DADRC_WERROR=ON -DCMAKE_POSITION_INDEPENDENT_CODE=ON)
elseif(MODE STREQUAL "fetchcontent")
  # The files of the checkout as git lists them (tracked and new, the ignored
  # ones left out, as they are on disk), in one archive that FetchContent
  # unpacks; not a git checkout: every file but build/ and .git/.
  find_program(GIT git)
  set(_files "")
  if(GIT AND EXISTS ${SOURCE_DIR}/.git)
    execute_process(COMMAND ${GIT} ls-files --cached --others --exclude-standard WORKING_DIRECTORY ${SOURCE_DIR}
                    OUTPUT_VARIABLE _listed RESULT_VARIABLE rc)
    if(NOT rc EQUAL 0)
      message(FATAL_ERROR "consumer ${MODE}: git ls-files failed in ${SOURCE_DIR}")
    endif()
    string(REPLACE "\n" ";" _listed "${_listed}")
    foreach(f IN LISTS _listed)
      if(f AND EXISTS ${SOURCE_DIR}/${f} AND NOT IS_DIRECTORY ${SOURCE_DIR}/${f})  # deleted, or a submodule
        list(APPEND _files ${f})
      endif()
    endforeach()
  else()
    file(GLOB_RECURSE _files RELATIVE ${SOURCE_DIR} ${SOURCE_DIR}/*)
    list(FILTER _files EXCLUDE REGEX "^(build|\\.git|tests/web/node_modules)/")
  endif()
  list(JOIN _files "\n" _list)
  file(WRITE ${WORK}/files.txt "${_list}\n")
  step("archive of ${SOURCE_DIR}" ${CMAKE_COMMAND} -E chdir ${SOURCE_DIR}
       ${CMAKE_COMMAND} -E tar cf ${WORK}/adrc-src.tar --files-from=${WORK}/files.txt)
  file(SHA256 ${WORK}/adrc-src.tar _sha)
  list(APPEND args -DADRC_CONSUMER_URL=${WORK}/adrc-src.tar -DADRC_CONSUMER_URL_HASH=SHA256=${_sha})
else()
  message(FATAL_ERROR "check.cmake: MODE='${MODE}': one of package, installed, subdirectory, fetchcontent")
endif()

step("configure" ${CMAKE_COMMAND} -S ${project} -B ${WORK}/build ${args})
# Only the consumer's targets (and what they link); FetchContent's adrc is in ALL.
# FetchContent checks the mechanism (the archive, its hash, the targets it
# declares) with the header-only core: its compiled libraries are the
# checkout's, which add_subdirectory builds already (a third cold build of
# adrc::design would add minutes to CI for nothing new).
set(_targets core_step lqr_gain)
if(MODE STREQUAL "package" OR MODE STREQUAL "installed")
  list(APPEND _targets libraries_check)
elseif(MODE STREQUAL "fetchcontent")
  set(_targets core_step)
endif()
include(ProcessorCount)
ProcessorCount(_jobs)
if(_jobs EQUAL 0)
  set(_jobs 2)
endif()
step("build ${_targets}" ${CMAKE_COMMAND} --build ${WORK}/build --target ${_targets} -j ${_jobs})
foreach(_t IN LISTS _targets)  # each prints one line: what it checked
  step("run ${_t}" ${WORK}/build/${_t})
  string(STRIP "${step_output}" step_output)
  message(STATUS "  ${step_output}")
endforeach()
math(EXPR _total "${_last} - ${_t0}")
message(STATUS "consumer ${MODE}: ok in ${_total} s")
