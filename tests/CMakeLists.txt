# One GoogleTest binary per layer; the folders mirror include/adrc/.
find_package(GTest REQUIRED)
include(GoogleTest)

function(adrc_test_binary name folder)
  file(GLOB sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/${folder}/*.cpp)
  if(NOT sources)
    return()
  endif()
  add_executable(${name} ${sources})
  target_link_libraries(${name} PRIVATE ${ARGN} GTest::gtest_main GTest::gmock)
  target_compile_options(${name} PRIVATE ${ADRC_WARNINGS})
  target_compile_definitions(${name} PRIVATE
    ADRC_SOURCE_DIR="${PROJECT_SOURCE_DIR}" ADRC_BINARY_DIR="${PROJECT_BINARY_DIR}")
  gtest_discover_tests(${name} DISCOVERY_TIMEOUT 60)
endfunction()

adrc_test_binary(test_core core adrc::core)
adrc_test_binary(test_design design adrc::design)
adrc_test_binary(test_scenario scenario adrc::scenario)
adrc_test_binary(test_codegen codegen adrc::codegen adrc::report)
# emit_header_test.cpp compiles the generated header with the host compiler.
target_compile_definitions(test_codegen PRIVATE ADRC_CXX_COMPILER="${CMAKE_CXX_COMPILER}")
adrc_test_binary(test_sim sim adrc::sim)
adrc_test_binary(test_report report adrc::report)
adrc_test_binary(test_studies studies adrc::studies adrc::report)
adrc_test_binary(test_ident ident adrc::ident)

# The include graph keeps the layers, and no source file is over 600 lines (docs/architecture.md).
add_test(NAME Architecture.Layers COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/architecture/check_layers.py
         ${PROJECT_SOURCE_DIR})
add_test(NAME Architecture.FileSizes COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/architecture/check_sizes.py
         ${PROJECT_SOURCE_DIR})

if(ADRC_EMBEDDED_CHECKS)
  add_subdirectory(embedded)
endif()
add_subdirectory(cli)
add_subdirectory(crosscheck)
add_subdirectory(fuzz)  # the fuzz targets replayed over their seeds (gcc)
add_subdirectory(web)  # the web tuner: wasm against native, and the page in chromium
add_subdirectory(release)  # one version everywhere; a man page per CLI command
add_subdirectory(consumer)  # adrc as a dependency: find_package, add_subdirectory, FetchContent
if(TARGET _adrc)
  add_subdirectory(python)  # pytest suite of the Python package
endif()
