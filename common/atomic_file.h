#pragma once
/// @file
/// Writing result files so that no half-written file ever survives: the bytes go to a temporary
/// file in the same directory, are flushed to disk, and the temporary is renamed over the target.

#include <filesystem>
#include <string_view>

namespace vantage::common {

/// Writes `contents` to `path` atomically (temp file + fsync + rename in the same directory).
/// The parent directory must exist.
/// The temporary has a random name (mkstemp: O_CREAT | O_EXCL, so no symlink is followed); a
/// symlink at `path` is replaced by the file, its target left alone.
/// @throws std::system_error (a std::runtime_error) naming the path, with the errno, when the
///         directory is not writable or the write fails (e.g. ENOSPC); std::runtime_error when the
///         directory is missing. The target is then left as it was and no temporary remains.
void WriteFileAtomically(const std::filesystem::path& path, std::string_view contents);

}  // namespace vantage::common
