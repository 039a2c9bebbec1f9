# Tests mirror the source tree: tests/planner/core/pose_test.cc tests planner/core/pose.h.
# Register a GoogleTest file with one line:
#   vantage_test(planner/core/pose_test.cc vantage_planner)
include(GoogleTest)

# vantage_test(SOURCE LIBS...): builds SOURCE (relative to tests/) into its own test binary,
# linked with LIBS and GoogleTest, and registers each of its TESTs with ctest.
function(vantage_test source)
  string(REGEX REPLACE "\\.cc$" "" name "${source}")
  string(REPLACE "/" "_" name "${name}")
  add_executable(${name} "${PROJECT_SOURCE_DIR}/tests/${source}")
  target_link_libraries(${name} PRIVATE ${ARGN} vantage_test_support GTest::gmock GTest::gtest_main)
  vantage_strict(${name})
  set(labels "")
  # A test linking the simulator library stays out of the subset (sim_campaign_suite_test: it
  # would pull Bullet, urdfdom, assimp and OSMesa sources into the sanitized build).
  if(name MATCHES "${vantage_sanitizer_ci_tests}" AND NOT "vantage_sim" IN_LIST ARGN)
    set(labels sanitizer_ci)
    add_dependencies(sanitizer_ci_tests ${name})
  endif()
  # DISCOVERY_TIMEOUT: listing the tests of the largest binaries takes over the default 5 s under
  # ASan on a loaded machine.
  gtest_discover_tests(${name} DISCOVERY_MODE PRE_TEST DISCOVERY_TIMEOUT 120 TEST_PREFIX "${name}."
                       PROPERTIES TIMEOUT 600 LABELS "${labels}")
endfunction()

# The tests CI also runs under ASan + UBSan (tools/run.sh test with CI=true; the label
# sanitizer_ci, built by the target sanitizer_ci_tests): the planner's (its readers of parameter
# files, the object database and PCD files, and perception and decision on them) and the campaign
# runner's (results.jsonl, campaign.json, the Slurm script, child processes and signals). Their
# libraries build without Bullet, urdfdom, assimp and OSMesa, which keeps that build short; the
# simulator's tests run sanitized with VANTAGE_SANITIZE=1 tools/run.sh test.
set(vantage_sanitizer_ci_tests "^(common_|planner_|sim_campaign_)")
add_custom_target(sanitizer_ci_tests)

# vantage_bench(SOURCE LIBS...): a Google Benchmark binary, built by default, not run by ctest.
# `tools/run.sh bench` runs them all.
function(vantage_bench source)
  string(REGEX REPLACE "\\.cc$" "" name "${source}")
  string(REPLACE "/" "_" name "${name}")
  add_executable(${name} "${PROJECT_SOURCE_DIR}/tests/${source}")
  target_link_libraries(${name} PRIVATE ${ARGN} vantage_test_support benchmark::benchmark)
  set_target_properties(${name} PROPERTIES RUNTIME_OUTPUT_DIRECTORY "${PROJECT_BINARY_DIR}/bench")
  vantage_strict(${name})
endfunction()

add_library(vantage_test_support INTERFACE)
target_include_directories(vantage_test_support INTERFACE "${PROJECT_SOURCE_DIR}")
target_compile_definitions(vantage_test_support INTERFACE
                           VANTAGE_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
                           VANTAGE_BINARY_DIR="${PROJECT_BINARY_DIR}")

add_subdirectory(common)
add_subdirectory(planner)
add_subdirectory(sim)
add_subdirectory(tools)
add_subdirectory(bench)
add_subdirectory(python)
add_subdirectory(fuzz)
