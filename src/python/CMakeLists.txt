# python: the pybind11 extension adrc._adrc, a thin layer over the C++ library
# (design, sim, io, report), and the pure-Python package python/adrc/ copied
# next to it, so that
#   PYTHONPATH=build/<preset>/python python3 -c "import adrc"
# works from the build tree. Skipped when pybind11 is not installed, and in
# sanitizer builds (an ASan-instrumented extension needs libasan preloaded
# into the interpreter; the release build compiles and tests the bindings).
if(ADRC_SANITIZE)
  message(STATUS "adrc python: skipped (ADRC_SANITIZE)")
  return()
endif()

# Debian's pybind11 and numpy are installed for the system interpreter, which
# need not be the first python3 on PATH (pyenv, conda): prefer it.
if(NOT ADRC_PYTHON)
  find_program(ADRC_PYTHON NAMES python3 PATHS /usr/bin NO_DEFAULT_PATH)
  if(NOT ADRC_PYTHON)
    find_program(ADRC_PYTHON NAMES python3)
  endif()
endif()
set(ADRC_PYTHON "${ADRC_PYTHON}" CACHE FILEPATH "Python interpreter for the adrc bindings and their tests")
set(Python_EXECUTABLE "${ADRC_PYTHON}")
set(PYBIND11_FINDPYTHON ON)
find_package(pybind11 2.6 CONFIG QUIET)
if(NOT pybind11_FOUND)
  message(STATUS "adrc python: skipped (pybind11 not found; Debian: pybind11-dev python3-pybind11)")
  return()
endif()
message(STATUS "adrc python: pybind11 ${pybind11_VERSION}, ${Python_EXECUTABLE}")

# The extension links the static libraries, so they must be position independent.
set_target_properties(adrc_design adrc_sim adrc_scenario adrc_codegen adrc_studies adrc_report PROPERTIES POSITION_INDEPENDENT_CODE ON)

set(ADRC_PYTHON_PACKAGE_DIR ${PROJECT_BINARY_DIR}/python/adrc)
pybind11_add_module(_adrc module.cpp bind_options.cpp bind_design.cpp bind_plants.cpp bind_sim.cpp bind_controller.cpp
                   bind_analysis.cpp bind_studies.cpp bind_robust.cpp)
target_link_libraries(_adrc PRIVATE adrc::report adrc::studies adrc::codegen adrc::scenario adrc::sim adrc::design)
target_compile_options(_adrc PRIVATE ${ADRC_WARNINGS})
target_compile_definitions(_adrc PRIVATE ADRC_VERSION="${PROJECT_VERSION}")
set_target_properties(_adrc PROPERTIES LIBRARY_OUTPUT_DIRECTORY ${ADRC_PYTHON_PACKAGE_DIR})

# The pure-Python part, copied on every build so edits show up in the build tree.
file(GLOB ADRC_PY_SOURCES CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/python/adrc/*.py)
set(_copies "")
foreach(src ${ADRC_PY_SOURCES})
  get_filename_component(_name ${src} NAME)
  add_custom_command(OUTPUT ${ADRC_PYTHON_PACKAGE_DIR}/${_name}
                     COMMAND ${CMAKE_COMMAND} -E copy_if_different ${src} ${ADRC_PYTHON_PACKAGE_DIR}/${_name}
                     DEPENDS ${src} VERBATIM)
  list(APPEND _copies ${ADRC_PYTHON_PACKAGE_DIR}/${_name})
endforeach()
add_custom_target(adrc_python ALL DEPENDS ${_copies} _adrc)

# adrc.identify (bind_ident.cpp): the ident layer.
target_sources(_adrc PRIVATE bind_ident.cpp)
target_link_libraries(_adrc PRIVATE adrc::ident)
set_target_properties(adrc_ident PROPERTIES POSITION_INDEPENDENT_CODE ON)
