# Compile settings for vantage's own targets. Third-party headers come in as SYSTEM include
# directories through their imported targets, so these warnings apply to our code only.

# vantage_strict(TARGET): strict warnings as errors, plus the sanitizers when VANTAGE_SANITIZE is on.
function(vantage_strict target)
  target_compile_options(${target} PRIVATE -Wall -Wextra -Wpedantic -Wshadow -Werror)
  if(VANTAGE_SANITIZE)
    target_compile_options(${target} PRIVATE -fsanitize=address,undefined -fno-omit-frame-pointer
                                             -fno-sanitize-recover=undefined)
    target_link_options(${target} PRIVATE -fsanitize=address,undefined)
  endif()
endfunction()
