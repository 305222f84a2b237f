cmake_minimum_required(VERSION 3.25)
project(adrc VERSION 0.1.0 LANGUAGES C CXX)

option(ADRC_SANITIZE "Build with AddressSanitizer and UndefinedBehaviorSanitizer" OFF)
option(ADRC_EMBEDDED_CHECKS "Cross-compile the runtime core with avr-gcc and arm-none-eabi-gcc as tests" OFF)
# As a subproject (add_subdirectory, FetchContent: docs/install.md) adrc builds
# its libraries and the CLI: the tests, benchmarks, Python module, -Werror and
# install rules are then off unless asked for.
option(ADRC_BUILD_TESTS "Build the GoogleTest suite" ${PROJECT_IS_TOP_LEVEL})
option(ADRC_BUILD_BENCH "Build the benchmarks (bench/; needs Google Benchmark)" ${PROJECT_IS_TOP_LEVEL})
option(ADRC_BUILD_PYTHON "Build the Python module (src/python/; needs pybind11)" ${PROJECT_IS_TOP_LEVEL})
option(ADRC_WERROR "Warnings are errors" ${PROJECT_IS_TOP_LEVEL})
option(ADRC_INSTALL "Install rules, the CMake package and the .deb (cmake/install.cmake)" ${PROJECT_IS_TOP_LEVEL})
option(ADRC_FUZZ "Build the libFuzzer targets (fuzz/; clang, with ADRC_SANITIZE)" OFF)
# OFF: no Fortran, SLICOT or LAPACK (a WebAssembly build, issue 15); the
# design layer then uses its Eigen-only kernels (include/adrc/design/portable.hpp).
option(ADRC_WITH_SLICOT "Solve Riccati equations, place poles and compute norms with SLICOT/LAPACK" ON)
# OFF: equation plants ([plant.equations]) are refused with a message (the
# WebAssembly build: muparser is a compiled library without one).
option(ADRC_WITH_MUPARSER "Equation plants, evaluated with muparser" ON)
if(EMSCRIPTEN)  # the web tuner (src/web/, web/; the wasm preset): the libraries and the facade only
  set(ADRC_WITH_SLICOT OFF CACHE BOOL "" FORCE)
  set(ADRC_WITH_MUPARSER OFF CACHE BOOL "" FORCE)
  set(ADRC_BUILD_TESTS OFF CACHE BOOL "" FORCE)
  set(ADRC_BUILD_BENCH OFF CACHE BOOL "" FORCE)
  set(ADRC_EMBEDDED_CHECKS OFF CACHE BOOL "" FORCE)
  set(ADRC_SIM_FIXED_MAX_N 0 CACHE STRING "" FORCE)  # run-time plants padded: a 40% smaller module
  # The library reports bad input by exceptions; emscripten's default aborts on
  # throw. WebAssembly's own exceptions (node >= 17, chromium >= 95): the
  # JavaScript-emulated ones (-fexceptions) route every call that may throw
  # through JavaScript and made the module twice as slow and 30% larger.
  add_compile_options(-fwasm-exceptions)
  add_link_options(-fwasm-exceptions)
endif()
if(ADRC_WITH_SLICOT)
  enable_language(Fortran)
endif()

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)

# Warnings are errors in everything the project compiles itself (as a
# subproject, another compiler's new warning must not break its parent).
set(ADRC_WARNINGS -Wall -Wextra -Wpedantic -Wshadow -Wnon-virtual-dtor)
if(ADRC_WERROR)
  list(APPEND ADRC_WARNINGS -Werror)
endif()

if(ADRC_SANITIZE)
  add_compile_options(-fsanitize=address,undefined -fno-omit-frame-pointer -fno-sanitize-recover=undefined)
  add_link_options(-fsanitize=address,undefined)
endif()
if(ADRC_FUZZ)  # coverage instrumentation for libFuzzer in everything; fuzz/ links the driver
  add_compile_options(-fsanitize=fuzzer-no-link)
endif()

if(EMSCRIPTEN)
  include(cmake/wasm_deps.cmake)
else()
  find_package(Eigen3 3.3 REQUIRED NO_MODULE)
  find_package(tomlplusplus REQUIRED)
  find_package(nlohmann_json 3 REQUIRED)
  find_package(CLI11 REQUIRED)
  find_package(fmt REQUIRED)
  find_package(Boost REQUIRED)
endif()
if(ADRC_WITH_SLICOT)
  find_package(LAPACK REQUIRED)
  include(cmake/adrc_slicot.cmake)  # adrc::slicot, found the same way by adrcConfig.cmake
  if(NOT TARGET adrc::slicot)
    message(FATAL_ERROR "SLICOT not found (Debian: apt-get install libslicot-dev), or configure with -DADRC_WITH_SLICOT=OFF")
  endif()
endif()
include(GNUInstallDirs)

# core: the runtime controller, header-only, C++14, no heap, no exceptions, no STL.
add_library(adrc_core INTERFACE)
target_include_directories(adrc_core INTERFACE $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}/include>
                           $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
target_compile_features(adrc_core INTERFACE cxx_std_14)
add_library(adrc::core ALIAS adrc_core)

# The layers, each on the ones before it (docs/architecture.md).
add_subdirectory(src/design)
add_subdirectory(src/sim)
add_subdirectory(src/scenario)
add_subdirectory(src/codegen)
add_subdirectory(src/studies)
add_subdirectory(src/report)
add_subdirectory(src/web)  # the web tuner's facade: the wasm module, or its native twin
if(EMSCRIPTEN)
  return()
endif()
add_subdirectory(src/ident)  # identification from measured data (Ceres Solver); not in the wasm build
add_subdirectory(apps/adrc)
if(ADRC_BUILD_PYTHON)
  add_subdirectory(src/python)  # the Python module; skips itself without pybind11
endif()
include(cmake/arduino.cmake)  # the Arduino library and its zip (target arduino_zip)
include(cmake/man_pages.cmake)  # a man page per CLI command (help2man), installed
if(ADRC_INSTALL)
  include(cmake/install.cmake)  # cmake --install, find_package(adrc), adrc-core.pc, cpack -G DEB
endif()

if(ADRC_BUILD_BENCH)
  find_package(benchmark QUIET)
  if(benchmark_FOUND)
    add_subdirectory(bench)
  endif()
endif()

if(ADRC_FUZZ)
  add_subdirectory(fuzz)
endif()

if(ADRC_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()
