# The libFuzzer targets of fuzz/ as plain executables (replay_main.cpp) that
# CTest runs over the seed corpus (fuzz/seed_corpus.sh): the harnesses and the
# seeds are checked by gcc in the release and the ASan + UBSan builds, where
# scripts/fuzz's clang build (docs/reliability.md) would cost CI a second
# sanitized build of the libraries.
set(ADRC_FUZZ_TARGETS scenario equations sweep_spec constraints uncertainty_spec emit_header data_csv)
set(ADRC_FUZZ_LIB_data_csv adrc::ident)
set(ADRC_FUZZ_LIB_constraints adrc::studies)
set(corpus ${CMAKE_CURRENT_BINARY_DIR}/corpus)
add_test(NAME Fuzz.SeedCorpus COMMAND ${PROJECT_SOURCE_DIR}/fuzz/seed_corpus.sh ${corpus})
set_tests_properties(Fuzz.SeedCorpus PROPERTIES FIXTURES_SETUP fuzz_corpus)
foreach(name IN LISTS ADRC_FUZZ_TARGETS)
  add_executable(fuzz_replay_${name} ${PROJECT_SOURCE_DIR}/fuzz/fuzz_${name}.cpp replay_main.cpp)
  if(DEFINED ADRC_FUZZ_LIB_${name})
    target_link_libraries(fuzz_replay_${name} PRIVATE ${ADRC_FUZZ_LIB_${name}})
  else()
    target_link_libraries(fuzz_replay_${name} PRIVATE adrc::codegen)
  endif()
  target_compile_options(fuzz_replay_${name} PRIVATE ${ADRC_WARNINGS})
  add_test(NAME Fuzz.Replay.${name} COMMAND fuzz_replay_${name} ${corpus}/${name})
  set_tests_properties(Fuzz.Replay.${name} PROPERTIES FIXTURES_REQUIRED fuzz_corpus)
endforeach()
