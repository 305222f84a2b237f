# A project that uses adrc as a dependency (docs/install.md), in one of three
# ways, ADRC_CONSUMER_MODE:
#   package       find_package(adrc CONFIG): an installed tree (CMAKE_PREFIX_PATH) or the .deb
#   subdirectory  add_subdirectory(ADRC_CONSUMER_SOURCE): a checkout
#   fetchcontent  FetchContent from ADRC_CONSUMER_URL: an archive of the sources
# tests/consumer/check.cmake configures, builds and runs it (CTest Consumer.*).
cmake_minimum_required(VERSION 3.25)
project(adrc_consumer LANGUAGES CXX)

set(ADRC_CONSUMER_MODE "package" CACHE STRING "package, subdirectory or fetchcontent")
set(ADRC_CONSUMER_SOURCE "" CACHE PATH "subdirectory: the adrc checkout")
set(ADRC_CONSUMER_URL "" CACHE STRING "fetchcontent: an archive of adrc's sources (a file path or URL)")
set(ADRC_CONSUMER_URL_HASH "" CACHE STRING "fetchcontent: SHA256=<hash of the archive>")
set(ADRC_CONSUMER_EXPECT_DIR "" CACHE PATH "package: the folder adrcConfig.cmake must be found in")
option(ADRC_CONSUMER_LIBRARIES "Also check the upper libraries (adrc::report, ::studies, ::scenario, ::sim, ::codegen)" OFF)

if(ADRC_CONSUMER_MODE STREQUAL "package")
  # The core alone loads no dependency: firmware builds need no Eigen.
  find_package(adrc 0.1 CONFIG REQUIRED COMPONENTS core)
  if(TARGET adrc::design OR TARGET Eigen3::Eigen)
    message(FATAL_ERROR "find_package(adrc COMPONENTS core) loaded more than adrc::core")
  endif()
  find_package(adrc 0.1 CONFIG REQUIRED)
  message(STATUS "adrc ${adrc_VERSION} from ${adrc_DIR}")
  if(ADRC_CONSUMER_EXPECT_DIR AND NOT adrc_DIR STREQUAL ADRC_CONSUMER_EXPECT_DIR)
    message(FATAL_ERROR "adrc was found in ${adrc_DIR}, not in ${ADRC_CONSUMER_EXPECT_DIR}")
  endif()
elseif(ADRC_CONSUMER_MODE STREQUAL "subdirectory")
  if(NOT EXISTS "${ADRC_CONSUMER_SOURCE}/CMakeLists.txt")
    message(FATAL_ERROR "ADRC_CONSUMER_SOURCE='${ADRC_CONSUMER_SOURCE}' is not an adrc checkout")
  endif()
  add_subdirectory(${ADRC_CONSUMER_SOURCE} adrc EXCLUDE_FROM_ALL)
elseif(ADRC_CONSUMER_MODE STREQUAL "fetchcontent")
  if(NOT ADRC_CONSUMER_URL)
    message(FATAL_ERROR "fetchcontent needs ADRC_CONSUMER_URL")
  endif()
  include(FetchContent)
  FetchContent_Declare(adrc URL ${ADRC_CONSUMER_URL} URL_HASH ${ADRC_CONSUMER_URL_HASH} DOWNLOAD_EXTRACT_TIMESTAMP ON)
  FetchContent_MakeAvailable(adrc)  # adrc's targets join ALL before CMake 3.28: build yours by name
else()
  message(FATAL_ERROR "ADRC_CONSUMER_MODE='${ADRC_CONSUMER_MODE}': one of package, subdirectory, fetchcontent")
endif()
foreach(target adrc::core adrc::design)
  if(NOT TARGET ${target})
    message(FATAL_ERROR "${ADRC_CONSUMER_MODE}: no target ${target}")
  endif()
endforeach()

enable_testing()
set(warnings -Wall -Wextra -Wpedantic -Wshadow -Werror)

# The runtime core as firmware compiles it: C++14, no extensions.
add_executable(core_step core_step.cpp)
target_link_libraries(core_step PRIVATE adrc::core)
set_target_properties(core_step PROPERTIES CXX_STANDARD 14 CXX_STANDARD_REQUIRED ON CXX_EXTENSIONS OFF)
target_compile_options(core_step PRIVATE ${warnings})
add_test(NAME core_step COMMAND core_step)

# A compiled library: the design layer (Eigen, SLICOT/LAPACK); C++17 comes from adrc::design.
add_executable(lqr_gain lqr_gain.cpp)
target_link_libraries(lqr_gain PRIVATE adrc::design)
target_compile_options(lqr_gain PRIVATE ${warnings})
add_test(NAME lqr_gain COMMAND lqr_gain)

if(ADRC_CONSUMER_LIBRARIES)
  add_executable(libraries_check libraries_check.cpp)
  target_link_libraries(libraries_check PRIVATE adrc::report adrc::codegen adrc::studies adrc::scenario adrc::sim)
  target_compile_options(libraries_check PRIVATE ${warnings})
  add_test(NAME libraries_check COMMAND libraries_check)
endif()
