#include "sim/robot/package_paths.h"

#include <cstdlib>
#include <stdexcept>

namespace vantage::sim {

void PackagePaths::Add(std::string name, std::filesystem::path dir) {
  if (name.empty() || dir.empty()) {
    throw std::invalid_argument("package path entry needs a package name and a directory");
  }
  entries_.emplace_back(std::move(name), std::move(dir));
}

void PackagePaths::AddSpec(std::string_view spec) {
  const std::size_t eq = spec.find('=');
  if (eq == std::string_view::npos || eq == 0 || eq + 1 == spec.size()) {
    throw std::invalid_argument("package path entry '" + std::string(spec) +
                                "' is not of the form NAME=DIR");
  }
  Add(std::string(spec.substr(0, eq)), std::filesystem::path(std::string(spec.substr(eq + 1))));
}

void PackagePaths::AddList(std::string_view list, std::string_view origin) {
  std::size_t start = 0;
  while (start <= list.size()) {
    std::size_t end = list.find(':', start);
    if (end == std::string_view::npos) end = list.size();
    const std::string_view entry = list.substr(start, end - start);
    if (!entry.empty()) {
      try {
        AddSpec(entry);
      } catch (const std::invalid_argument& e) {
        throw std::invalid_argument(std::string(origin) + ": " + e.what());
      }
    }
    start = end + 1;
  }
}

void PackagePaths::AddFromEnvironment() {
  if (const char* env = std::getenv("VANTAGE_PACKAGE_PATH"); env != nullptr) AddList(env);
}

std::filesystem::path PackagePaths::Resolve(std::string_view uri,
                                            const std::filesystem::path& base_dir) const {
  constexpr std::string_view kPackage = "package://";
  constexpr std::string_view kFile = "file://";
  if (uri.substr(0, kPackage.size()) == kPackage) {
    const std::string_view rest = uri.substr(kPackage.size());
    const std::size_t slash = rest.find('/');
    const std::string name(rest.substr(0, slash));
    const std::string relative =
        slash == std::string_view::npos ? std::string() : std::string(rest.substr(slash + 1));
    std::filesystem::path first;
    for (const auto& [package, dir] : entries_) {
      if (package != name) continue;
      std::filesystem::path candidate = dir / relative;
      if (std::filesystem::exists(candidate)) return candidate;
      if (first.empty()) first = std::move(candidate);
    }
    if (!first.empty()) return first;
    std::string known;
    for (const auto& entry : entries_) known += (known.empty() ? "" : ", ") + entry.first;
    throw std::runtime_error(
        "'" + std::string(uri) + "' names package '" + name +
        "', which has no package path (known: " + (known.empty() ? "none" : known) +
        "); give --package-path " + name + "=DIR or set VANTAGE_PACKAGE_PATH");
  }
  if (uri.substr(0, kFile.size()) == kFile) {
    return std::filesystem::path(std::string(uri.substr(kFile.size())));
  }
  const std::filesystem::path path{std::string(uri)};
  return path.is_absolute() ? path : base_dir / path;
}

}  // namespace vantage::sim
