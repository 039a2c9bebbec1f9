#pragma once
/// @file
/// Where `package://NAME/...` URIs point: an ordered list of NAME=DIR entries, filled from the
/// command line (`--package-path NAME=DIR`) and from $VANTAGE_PACKAGE_PATH.

#include <filesystem>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

namespace vantage::sim {

/// An ordered search path for ROS-style package URIs. Entries added first are searched first.
class PackagePaths {
 public:
  /// Adds the package root `dir` for package `name` (both non-empty).
  /// @throws std::invalid_argument when either is empty.
  void Add(std::string name, std::filesystem::path dir);

  /// Adds one "NAME=DIR" entry, as `--package-path` takes it.
  /// @throws std::invalid_argument naming the entry when it has no '=', or an empty side.
  void AddSpec(std::string_view spec);

  /// Adds the entries of a ':'-separated list of NAME=DIR (the $VANTAGE_PACKAGE_PATH format);
  /// empty entries are skipped. @throws std::invalid_argument as AddSpec, naming `origin`.
  void AddList(std::string_view list, std::string_view origin = "VANTAGE_PACKAGE_PATH");

  /// Adds the entries of $VANTAGE_PACKAGE_PATH, if it is set.
  void AddFromEnvironment();

  /// Resolves a geometry URI to a file path:
  /// - `package://NAME/REL` → `DIR/REL` for the first entry of NAME whose `DIR/REL` exists (or,
  ///   when none exists, the first entry's `DIR/REL`, so the caller can report it);
  /// - `file:///abs/path` → `/abs/path`;
  /// - an absolute path → itself; a relative path → `base_dir / path`.
  /// @throws std::runtime_error naming the URI and the known packages when NAME has no entry.
  std::filesystem::path Resolve(std::string_view uri, const std::filesystem::path& base_dir) const;

  const std::vector<std::pair<std::string, std::filesystem::path>>& entries() const {
    return entries_;
  }

 private:
  std::vector<std::pair<std::string, std::filesystem::path>> entries_;
};

}  // namespace vantage::sim
