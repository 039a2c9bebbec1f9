# Tests of the command-line tools and of the project's own rules, run as scripts.
set(tools_dir "${PROJECT_SOURCE_DIR}/tests/tools")

add_test(NAME tools.format_check COMMAND bash "${tools_dir}/format_check.sh" "${PROJECT_SOURCE_DIR}")

# The planner include rule: a forbidden include must fail the scan, a clean file must pass.
add_test(NAME tools.planner_include_check_rejects_bullet
         COMMAND "${CMAKE_COMMAND}" "-DSOURCES=${tools_dir}/fixtures/planner_with_bullet.cc.txt"
                 -P "${PROJECT_SOURCE_DIR}/cmake/CheckPlannerIncludes.cmake")
set_tests_properties(tools.planner_include_check_rejects_bullet PROPERTIES WILL_FAIL TRUE)
add_test(NAME tools.planner_include_check_rejects_assimp
         COMMAND "${CMAKE_COMMAND}" "-DSOURCES=${tools_dir}/fixtures/planner_with_assimp.cc.txt"
                 -P "${PROJECT_SOURCE_DIR}/cmake/CheckPlannerIncludes.cmake")
set_tests_properties(tools.planner_include_check_rejects_assimp PROPERTIES WILL_FAIL TRUE)
add_test(NAME tools.planner_include_check_accepts_clean
         COMMAND "${CMAKE_COMMAND}" "-DSOURCES=${PROJECT_SOURCE_DIR}/planner/core/pose.cc"
                 -P "${PROJECT_SOURCE_DIR}/cmake/CheckPlannerIncludes.cmake")

# The common include rule: common/ includes neither planner/ nor sim/.
add_test(NAME tools.common_include_check_rejects_planner
         COMMAND "${CMAKE_COMMAND}" "-DSOURCES=${tools_dir}/fixtures/common_with_planner.cc.txt"
                 -P "${PROJECT_SOURCE_DIR}/cmake/CheckCommonIncludes.cmake")
set_tests_properties(tools.common_include_check_rejects_planner PROPERTIES WILL_FAIL TRUE)
add_test(NAME tools.common_include_check_accepts_clean
         COMMAND "${CMAKE_COMMAND}" "-DSOURCES=${PROJECT_SOURCE_DIR}/common/atomic_file.cc"
                 -P "${PROJECT_SOURCE_DIR}/cmake/CheckCommonIncludes.cmake")

add_test(NAME tools.cli COMMAND bash "${tools_dir}/cli_test.sh" "$<TARGET_FILE:vantage>"
                                "${PROJECT_SOURCE_DIR}")

add_test(NAME tools.scene_cli COMMAND bash "${tools_dir}/scene_cli_test.sh" "$<TARGET_FILE:vantage>"
                                      "${PROJECT_SOURCE_DIR}")

add_test(NAME tools.laser_cli COMMAND bash "${tools_dir}/laser_cli_test.sh" "$<TARGET_FILE:vantage>"
                                      "${PROJECT_SOURCE_DIR}")
set_tests_properties(tools.laser_cli PROPERTIES TIMEOUT 300)

# `vantage campaign` end to end with the stand-in worker, and on a localhost Slurm it starts.
add_test(NAME tools.campaign_cli
         COMMAND bash "${tools_dir}/campaign_cli_test.sh" "$<TARGET_FILE:vantage>"
                 "$<TARGET_FILE:sim_campaign_fake_episode>")
set_tests_properties(tools.campaign_cli PROPERTIES TIMEOUT 300)
# `vantage campaign` with real episodes: forked workers equal `vantage episode`; crash, timeout, kill -9.
add_test(NAME tools.campaign_episodes
         COMMAND bash "${tools_dir}/campaign_episodes_test.sh" "$<TARGET_FILE:vantage>")
set_tests_properties(tools.campaign_episodes PROPERTIES TIMEOUT 600)
# `vantage report` on real episodes: a failure re-run with --snapshots, its PNGs in report.html.
add_test(NAME tools.campaign_report
         COMMAND bash "${tools_dir}/campaign_report_test.sh" "$<TARGET_FILE:vantage>")
set_tests_properties(tools.campaign_report PROPERTIES TIMEOUT 300)
add_test(NAME tools.slurm_campaign
         COMMAND bash "${tools_dir}/slurm_campaign_test.sh" "$<TARGET_FILE:vantage>"
                 "$<TARGET_FILE:sim_campaign_fake_episode>")
set_tests_properties(tools.slurm_campaign PROPERTIES TIMEOUT 120 SKIP_RETURN_CODE 77 RUN_SERIAL TRUE)

# `vantage perceive`: JSON and --png on a laser scan (a valid 1280 x 480 PNG, same bytes twice), a bad
# --png path exits 1 with no output left, other bad input.
add_test(NAME tools.perceive_cli COMMAND bash "${tools_dir}/perceive_cli_test.sh"
                                         "$<TARGET_FILE:vantage>" "${PROJECT_SOURCE_DIR}")
set_tests_properties(tools.perceive_cli PROPERTIES TIMEOUT 300)
# `vantage episode`: bad input, exit codes, no partial episode.json, 1 vs 2 threads.
add_test(NAME tools.episode_cli COMMAND bash "${tools_dir}/episode_cli_test.sh"
                                        "$<TARGET_FILE:vantage>" "${PROJECT_SOURCE_DIR}")
set_tests_properties(tools.episode_cli PROPERTIES TIMEOUT 300)

# `vantage objects generate|import|list|show`: a box imported end to end, a class regenerated from
# the catalog, bad input (a mesh, an object.yaml, a class catalog) exits 1 naming the
# file and field, nothing half-written.
add_test(NAME tools.objects_cli COMMAND bash "${tools_dir}/objects_cli_test.sh"
                                        "$<TARGET_FILE:vantage>" "${PROJECT_SOURCE_DIR}")
set_tests_properties(tools.objects_cli PROPERTIES TIMEOUT 300)

# Every kind of bad input (issue 21): exit 1, one named error line, nothing written, no hang.
add_test(NAME tools.bad_input_cli COMMAND bash "${tools_dir}/bad_input_cli_test.sh"
                                          "$<TARGET_FILE:vantage>" "${PROJECT_SOURCE_DIR}")
set_tests_properties(tools.bad_input_cli PROPERTIES TIMEOUT 600)
# The documentation: JSON Schemas against real records, report.html in a browser, the docs check.
# Python scripts run with Debian's /usr/bin/python3 (python3-jsonschema, python3-pil).
add_test(NAME tools.schema COMMAND /usr/bin/python3 "${tools_dir}/schema_test.py"
                                   "$<TARGET_FILE:vantage>" "${PROJECT_SOURCE_DIR}")
set_tests_properties(tools.schema PROPERTIES TIMEOUT 300 SKIP_RETURN_CODE 77)
# Skipped (77) with a message when Chromium is absent; the screenshot is left in the build tree.
add_test(NAME tools.report_browser
         COMMAND /usr/bin/python3 "${tools_dir}/report_browser_test.py" "$<TARGET_FILE:vantage>"
                 "${CMAKE_CURRENT_BINARY_DIR}/report_browser.png")
set_tests_properties(tools.report_browser PROPERTIES TIMEOUT 300 SKIP_RETURN_CODE 77)
# Every runnable sh block of README.md and docs/*.md exits 0; links between pages resolve.
add_test(NAME tools.docs_check COMMAND /usr/bin/python3 "${tools_dir}/docs_check.py"
                                       "${PROJECT_SOURCE_DIR}" "$<TARGET_FILE:vantage>")
set_tests_properties(tools.docs_check PROPERTIES TIMEOUT 600)
# tools/results.py at tiny sizes (one suite seed, paper scene 4, one benchmark binary): the header
# and the three sections of the page it writes.
add_test(NAME tools.results COMMAND /usr/bin/python3 "${tools_dir}/results_test.py"
                                    "${PROJECT_SOURCE_DIR}" "${PROJECT_BINARY_DIR}")
set_tests_properties(tools.results PROPERTIES TIMEOUT 300)
