# The seeded mutation fuzzer over the input readers (fuzz_readers.cc): one ctest per reader, each
# for VANTAGE_FUZZ_SECONDS (default 20) with a fixed seed; the kept regression inputs
# (regressions/READER/*) are replayed first. A failure leaves fuzz-crash-* in test_output/fuzz.
set(VANTAGE_FUZZ_SECONDS 20 CACHE STRING "seconds each fuzz_readers test mutates for")
add_executable(fuzz_readers "${PROJECT_SOURCE_DIR}/tests/fuzz/fuzz_readers.cc")
target_link_libraries(fuzz_readers PRIVATE vantage_sim vantage_objects vantage_test_support)
vantage_strict(fuzz_readers)
set(fuzz_dir "${PROJECT_BINARY_DIR}/test_output/fuzz")
file(MAKE_DIRECTORY "${fuzz_dir}")
foreach(reader scene perception_params decision_params object_yaml class_catalog pcd urdf results)
  add_test(NAME fuzz.${reader} COMMAND fuzz_readers ${reader} ${VANTAGE_FUZZ_SECONDS} 1
           WORKING_DIRECTORY "${fuzz_dir}")
  set_tests_properties(fuzz.${reader} PROPERTIES TIMEOUT 300)
endforeach()
