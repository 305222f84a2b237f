# CLI tests: run the adrc binary on the shipped scenarios and on bad input,
# checking exit codes, stdout and stderr (cli_test.py; /usr/bin/python3, no
# third-party modules).
find_program(ADRC_PYTHON3 NAMES python3 HINTS /usr/bin)
if(NOT ADRC_PYTHON3)
  message(WARNING "python3 not found: the Cli.* tests are not added")
  return()
endif()

set(ADRC_CLI_CHECKS
  CaseStudyText IwpText CaseStudyJson IwpJson
  MissingFile BadScenario BadDesignJson Usage Help Version
  RunJson RunText RunCsv RunErrors Reproduce ReproduceText ReproduceAtomic Plants Examples WebCaseStudyStep Analyze AnalyzeOut Sweep SweepErrors SweepInterrupt Shards GnuParallel Tune TuneErrors Robust RobustShards RobustErrors GnuParallelRobust)
foreach(check IN LISTS ADRC_CLI_CHECKS)
  add_test(NAME Cli.${check}
    COMMAND ${ADRC_PYTHON3} ${CMAKE_CURRENT_SOURCE_DIR}/cli_test.py
      $<TARGET_FILE:adrc> ${PROJECT_SOURCE_DIR} ${CMAKE_CURRENT_BINARY_DIR} ${check} ${PROJECT_VERSION})
  set_tests_properties(Cli.${check} PROPERTIES SKIP_RETURN_CODE 77)  # a missing optional tool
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
