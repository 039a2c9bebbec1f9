#pragma once
/// @file
/// Writing result files so that no half-written file ever survives: the bytes go to a temporary
/// file in the same directory, are flushed to disk, and the temporary is renamed over the target.

#include <filesystem>
#include <string_view>

namespace vantage::common {

/// Writes `contents` to `path` atomically (temp file + fsync + rename in the same directory).
/// The parent directory must exist.
/// @throws std::runtime_error naming the path when the directory is missing or not writable, or
///         the write fails; the target is then left as it was and no temporary remains.
void WriteFileAtomically(const std::filesystem::path& path, std::string_view contents);

}  // namespace vantage::common
