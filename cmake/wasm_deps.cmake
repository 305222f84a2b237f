# The WebAssembly build's dependencies (issue 15): Debian's header-only
# libraries (Eigen, toml++, nlohmann-json, fmt, Boost), seen through a folder
# of links in the build tree, so that /usr/include itself (glibc's headers)
# never comes before emscripten's libc. Defines the imported targets the
# native build gets from find_package. SLICOT/LAPACK (Fortran), muparser and
# NLopt are compiled libraries with no WebAssembly build: the design layer uses
# its Eigen-only kernels (ADRC_WITH_SLICOT=OFF), equation plants are refused
# (ADRC_WITH_MUPARSER=OFF), and studies/ (tune, worst case) is not built.
set(_inc ${CMAKE_BINARY_DIR}/wasm_include)
file(MAKE_DIRECTORY ${_inc})
foreach(_pair "Eigen=/usr/include/eigen3/Eigen" "unsupported=/usr/include/eigen3/unsupported"
              "toml++=/usr/include/toml++" "nlohmann=/usr/include/nlohmann" "fmt=/usr/include/fmt"
              "boost=/usr/include/boost")
  string(REPLACE "=" ";" _kv ${_pair})
  list(GET _kv 0 _name)
  list(GET _kv 1 _target)
  if(NOT EXISTS ${_target})
    message(FATAL_ERROR "the WebAssembly build needs ${_target} (Debian: libeigen3-dev libtomlplusplus-dev "
                        "nlohmann-json3-dev libfmt-dev libboost-dev)")
  endif()
  file(CREATE_LINK ${_target} ${_inc}/${_name} SYMBOLIC)
endforeach()

function(_adrc_header_target name)
  add_library(${name} INTERFACE IMPORTED GLOBAL)
  set_target_properties(${name} PROPERTIES INTERFACE_INCLUDE_DIRECTORIES ${_inc})
  target_compile_definitions(${name} INTERFACE ${ARGN})
endfunction()
_adrc_header_target(Eigen3::Eigen)
_adrc_header_target(tomlplusplus::tomlplusplus TOML_HEADER_ONLY=1)
_adrc_header_target(nlohmann_json::nlohmann_json)
_adrc_header_target(fmt::fmt FMT_HEADER_ONLY=1)
_adrc_header_target(Boost::headers)
