# libFuzzer targets (docs/reliability.md). Built by the fuzz preset (clang-14,
# ADRC_FUZZ and ADRC_SANITIZE: the library is compiled with ASan, UBSan and
# -fsanitize=fuzzer-no-link); run by scripts/fuzz. Build only `adrc_fuzz`:
# it needs the scenario and codegen libraries (and two studies sources), not the app, tests or bindings.
if(NOT CMAKE_CXX_COMPILER_ID MATCHES "Clang")
  message(FATAL_ERROR "ADRC_FUZZ needs clang (libFuzzer): use the fuzz preset")
endif()

# Each target links adrc::codegen (and the scenario layer), or ADRC_FUZZ_SOURCES_<name> and ADRC_FUZZ_LIBS_<name>.
set(ADRC_FUZZ_TARGETS scenario equations sweep_spec constraints uncertainty_spec emit_header data_csv)
# data_csv: the reader's one source, not the ident library (Ceres)
set(ADRC_FUZZ_SOURCES_data_csv ${PROJECT_SOURCE_DIR}/src/ident/data_csv.cpp)
set(ADRC_FUZZ_LIBS_data_csv Eigen3::Eigen)
# constraints: the two studies sources it needs, not the whole studies library (NLopt, threads)
set(ADRC_FUZZ_SOURCES_constraints ${PROJECT_SOURCE_DIR}/src/studies/constraints.cpp ${PROJECT_SOURCE_DIR}/src/studies/result_table.cpp)
set(ADRC_FUZZ_LIBS_constraints nlohmann_json::nlohmann_json fmt::fmt)
add_custom_target(adrc_fuzz)
foreach(name IN LISTS ADRC_FUZZ_TARGETS)
  add_executable(fuzz_${name} fuzz_${name}.cpp ${ADRC_FUZZ_SOURCES_${name}})
  if(DEFINED ADRC_FUZZ_LIBS_${name})
    target_include_directories(fuzz_${name} PRIVATE ${PROJECT_SOURCE_DIR}/include)
    target_link_libraries(fuzz_${name} PRIVATE ${ADRC_FUZZ_LIBS_${name}})
  else()
    target_link_libraries(fuzz_${name} PRIVATE adrc::codegen)
  endif()
  target_compile_options(fuzz_${name} PRIVATE ${ADRC_WARNINGS} -fsanitize=fuzzer)
  target_link_options(fuzz_${name} PRIVATE -fsanitize=fuzzer)
  set_target_properties(fuzz_${name} PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR})
  add_dependencies(adrc_fuzz fuzz_${name})
endforeach()
