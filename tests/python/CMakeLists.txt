# The Python package's tests: Debian's pytest under /usr/bin/python3, the package from the build
# tree, one ctest per file so that they run in parallel with the rest.
set(python_tests_dir "${PROJECT_SOURCE_DIR}/tests/python")
file(GLOB python_test_files CONFIGURE_DEPENDS "${python_tests_dir}/test_*.py")
foreach(test_file IN LISTS python_test_files)
  get_filename_component(name "${test_file}" NAME_WE)
  add_test(NAME python.${name}
           COMMAND "${Python_EXECUTABLE}" -m pytest -q -p no:cacheprovider "${test_file}")
  set_tests_properties(
    python.${name}
    PROPERTIES ENVIRONMENT
               "PYTHONPATH=${PROJECT_BINARY_DIR}/python;VANTAGE_BIN=$<TARGET_FILE:vantage>;VANTAGE_SOURCE_DIR=${PROJECT_SOURCE_DIR};PYTHONDONTWRITEBYTECODE=1"
               TIMEOUT 900)
endforeach()
