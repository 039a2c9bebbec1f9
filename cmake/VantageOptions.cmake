# Compile settings for vantage's own targets. Third-party headers come in as SYSTEM include
# directories through their imported targets, so these warnings apply to our code only.

# vantage_strict(TARGET): strict warnings as errors, plus the sanitizers when VANTAGE_SANITIZE is on.
function(vantage_strict target)
  target_compile_options(${target} PRIVATE -Wall -Wextra -Wpedantic -Wshadow -Werror)
  if(VANTAGE_SANITIZE)
    # -Wno-maybe-uninitialized: with ASan's instrumentation GCC 12 at -O3 reports
    # maybe-uninitialized inside libstdc++'s <regex> (std::regex_replace), a known false positive
    # of that flow-sensitive warning under sanitizers; the plain build keeps it as an error.
    target_compile_options(${target} PRIVATE -fsanitize=address,undefined -fno-omit-frame-pointer
                                             -fno-sanitize-recover=undefined -Wno-maybe-uninitialized)
    target_link_options(${target} PRIVATE -fsanitize=address,undefined)
    # Every sanitized program carries the project's sanitizer defaults (leak suppressions for
    # third-party libraries, UBSan stacks): they hold for ctest, the test scripts and a user's run
    # alike, and *_OPTIONS in the environment still override them.
    get_target_property(type ${target} TYPE)
    if(type STREQUAL "EXECUTABLE")
      target_sources(${target} PRIVATE "${PROJECT_SOURCE_DIR}/cmake/sanitizer_defaults.cc")
    endif()
  endif()
endfunction()
