# Campaign and report tests (label campaign): tools/campaign and tools/report on the real
# graspsim program. They run under Debian's /usr/bin/python3, which has python3-yaml and
# python3-matplotlib (a pyenv or venv python3 on the PATH may not). A test that cannot run here
# (no GNU parallel, no Chromium, no Slurm daemons) prints SKIPPED: and is reported as skipped.
find_program(GRASPSIM_DEBIAN_PYTHON python3 PATHS /usr/bin NO_DEFAULT_PATH)
if(NOT GRASPSIM_DEBIAN_PYTHON)
  message(STATUS "/usr/bin/python3 not found: the campaign tests are not registered")
  return()
endif()
set(_campaign_tests
  SpecErrors.test_bad_specs_are_one_line_exit_2
  SpecErrors.test_ids_are_stable_and_follow_the_settings
  LocalPool.test_pool_runs_all_records_failures_and_resumes
  LocalPool.test_killed_campaign_resumes_without_partial_or_duplicate_lines
  LocalPool.test_sigterm_stops_children_and_leaves_no_line_for_cut_jobs
  GnuParallel.test_parallel_local_and_sshlogin
  Slurm.test_slurm_array_on_a_one_node_cluster
  Report.test_report_page_loads_in_headless_chromium
  Report.test_bad_results_are_one_line_exit_2
)
foreach(t IN LISTS _campaign_tests)
  add_test(NAME campaign.${t} COMMAND ${GRASPSIM_DEBIAN_PYTHON} ${CMAKE_CURRENT_SOURCE_DIR}/campaign_test.py ${t})
  set_tests_properties(campaign.${t} PROPERTIES LABELS campaign TIMEOUT 240 SKIP_REGULAR_EXPRESSION "SKIPPED:"
    ENVIRONMENT "GRASPSIM=$<TARGET_FILE:graspsim>;CAMPAIGN_TEST_OUT=${CMAKE_CURRENT_BINARY_DIR}/output")
endforeach()
