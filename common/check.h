#pragma once
/// @file
/// Checks of internal invariants (the programmer's promises, not the user's input). Bad input
/// throws an exception naming the file and field; a broken invariant is a bug: VANTAGE_CHECK
/// prints the condition and where it failed and aborts, in every build type.

#include <cstdio>
#include <cstdlib>

namespace vantage::common {

[[noreturn]] inline void CheckFailed(const char* condition, const char* file, int line,
                                     const char* function) {
  std::fprintf(stderr, "vantage: internal error: %s:%d: %s: check failed: %s\n", file, line,
               function, condition);
  std::abort();
}

}  // namespace vantage::common

/// Aborts with the condition and its place when `condition` is false.
#define VANTAGE_CHECK(condition)                                                \
  do {                                                                          \
    if (!(condition)) {                                                         \
      ::vantage::common::CheckFailed(#condition, __FILE__, __LINE__, __func__); \
    }                                                                           \
  } while (false)
