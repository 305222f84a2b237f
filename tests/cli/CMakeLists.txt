# CLI tests: run the adrc binary on the shipped scenarios and on bad input,
# checking exit codes, stdout and stderr (/usr/bin/python3, no third-party
# modules).
find_program(ADRC_PYTHON3 NAMES python3 HINTS /usr/bin)
if(NOT ADRC_PYTHON3)
  message(WARNING "python3 not found: the Cli.* tests are not added")
  return()
endif()

# One file per command (<command>_test.py, sharing cli_support.py); each of its
# check_* functions is a test Cli.<CamelCase of the name>: a new check, or a
# new command's file, needs no line here.
file(GLOB ADRC_CLI_TEST_FILES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*_test.py)
list(FILTER ADRC_CLI_TEST_FILES EXCLUDE REGEX "pareto_cli_test\\.py$")
foreach(file IN LISTS ADRC_CLI_TEST_FILES)
  file(STRINGS ${file} defs REGEX "^def check_[a-z0-9_]+\\(")
  foreach(def IN LISTS defs)
    string(REGEX REPLACE "^def check_([a-z0-9_]+)\\(.*" "\\1" snake "${def}")
    string(REPLACE "_" ";" parts "${snake}")
    set(check "")
    foreach(part IN LISTS parts)
      string(SUBSTRING "${part}" 0 1 first)
      string(TOUPPER "${first}" first)
      string(SUBSTRING "${part}" 1 -1 rest)
      string(APPEND check "${first}${rest}")
    endforeach()
    add_test(NAME Cli.${check}
      COMMAND ${ADRC_PYTHON3} ${file} $<TARGET_FILE:adrc> ${PROJECT_SOURCE_DIR} ${CMAKE_CURRENT_BINARY_DIR} ${check}
        ${PROJECT_VERSION})
    set_tests_properties(Cli.${check} PROPERTIES SKIP_RETURN_CODE 77)  # a missing optional tool
  endforeach()
endforeach()

# adrc pareto (pareto_cli_test.py: a small sweep, the front recomputed in Python, bad input)
add_test(NAME Cli.Pareto
  COMMAND ${ADRC_PYTHON3} ${CMAKE_CURRENT_SOURCE_DIR}/pareto_cli_test.py $<TARGET_FILE:adrc> ${PROJECT_SOURCE_DIR})

# tools/slurm_local.sh (docs/scaling.md's Slurm recipe): a throw-away one-node
# Slurm cluster (munged, slurmctld, slurmd in a temp dir, on free ports), a
# 4-task job array of shards and an afterok merge job; the merged table must be
# the unsharded one. Skipped (77) unless root with slurm-wlm and munge.
add_test(NAME Cli.SlurmArray
  COMMAND bash ${PROJECT_SOURCE_DIR}/tools/slurm_local.sh $<TARGET_FILE:adrc>
    ${PROJECT_SOURCE_DIR}/scenarios/paper_case_study.toml 4)
set_tests_properties(Cli.SlurmArray PROPERTIES SKIP_RETURN_CODE 77 TIMEOUT 300)
# The same for adrc robust (ADRC_STUDY=robust): 3 array tasks of 8 samples' shards.
add_test(NAME Cli.SlurmArrayRobust
  COMMAND ${CMAKE_COMMAND} -E env ADRC_STUDY=robust bash ${PROJECT_SOURCE_DIR}/tools/slurm_local.sh
    $<TARGET_FILE:adrc> ${PROJECT_SOURCE_DIR}/scenarios/examples/robust_case_study.toml 3)
set_tests_properties(Cli.SlurmArrayRobust PROPERTIES SKIP_RETURN_CODE 77 TIMEOUT 300)
