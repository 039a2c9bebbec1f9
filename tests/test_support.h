#pragma once
// Helpers shared by the tests: where the source tree is, and where ../shared is (if anywhere).

#include <gtest/gtest.h>

#include <cstdlib>
#include <filesystem>
#include <optional>

namespace vantage::testing {

/// The checkout's root, as compiled in.
inline std::filesystem::path SourceDir() { return VANTAGE_SOURCE_DIR; }

/// The shared/ folder beside the checkout (or $VANTAGE_SHARED_DIR), if it exists. A user's
/// clone has none, so tests that need it skip.
inline std::optional<std::filesystem::path> SharedDir() {
  std::filesystem::path dir = SourceDir() / ".." / "shared";
  if (const char* env = std::getenv("VANTAGE_SHARED_DIR"); env != nullptr && *env != '\0') {
    dir = env;
  }
  if (!std::filesystem::is_directory(dir)) return std::nullopt;
  return std::filesystem::canonical(dir);
}

}  // namespace vantage::testing

/// Skips the current test, with a message, when ../shared is absent; otherwise defines
/// `shared_dir` (a std::filesystem::path) in the test body.
#define VANTAGE_REQUIRE_SHARED(shared_dir)                                               \
  const auto shared_dir##_opt = ::vantage::testing::SharedDir();                         \
  if (!shared_dir##_opt) {                                                               \
    GTEST_SKIP() << "../shared is absent (a user's clone has none); skipping this test"; \
  }                                                                                      \
  const std::filesystem::path shared_dir = *shared_dir##_opt
