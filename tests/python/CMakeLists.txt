# The Python package's tests: Debian's pytest under /usr/bin/python3, the package from the build
# tree, one ctest per file so that they run in parallel with the rest.
set(python_tests_dir "${PROJECT_SOURCE_DIR}/tests/python")
file(GLOB python_test_files CONFIGURE_DEPENDS "${python_tests_dir}/test_*.py")
# In a sanitized build the module needs the ASan runtime loaded first, before Python itself
# (which is not built with it): preload GCC's runtimes. Leak detection is off there: CPython keeps
# its interned objects and module state until exit by design, which LeakSanitizer reports.
set(python_sanitizer_env "")
if(VANTAGE_SANITIZE)
  execute_process(COMMAND "${CMAKE_CXX_COMPILER}" -print-file-name=libasan.so
                  OUTPUT_VARIABLE asan_runtime OUTPUT_STRIP_TRAILING_WHITESPACE)
  execute_process(COMMAND "${CMAKE_CXX_COMPILER}" -print-file-name=libubsan.so
                  OUTPUT_VARIABLE ubsan_runtime OUTPUT_STRIP_TRAILING_WHITESPACE)
  set(python_sanitizer_env ";LD_PRELOAD=${asan_runtime}:${ubsan_runtime};ASAN_OPTIONS=detect_leaks=0")
endif()
foreach(test_file IN LISTS python_test_files)
  get_filename_component(name "${test_file}" NAME_WE)
  add_test(NAME python.${name}
           COMMAND "${Python_EXECUTABLE}" -m pytest -q -p no:cacheprovider "${test_file}")
  set_tests_properties(
    python.${name}
    PROPERTIES ENVIRONMENT
               "PYTHONPATH=${PROJECT_BINARY_DIR}/python;VANTAGE_BIN=$<TARGET_FILE:vantage>;VANTAGE_SOURCE_DIR=${PROJECT_SOURCE_DIR};PYTHONDONTWRITEBYTECODE=1${python_sanitizer_env}"
               TIMEOUT 900)
endforeach()
