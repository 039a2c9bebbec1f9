#pragma once
/// @file
/// Reading an input file the user named, with the checks every reader needs first: the path is
/// a regular file (a FIFO with no writer would block for ever, a device never ends, a directory
/// is not text), and it is no larger than the reader's stated bound, so no input can make the
/// program exceed a stated memory before it even parses.

#include <cstdint>
#include <filesystem>
#include <string>

namespace vantage {

/// The size bound of text inputs (scene, parameter, object.yaml, URDF files): 16 MiB, about
/// 100 times the largest file the project ships (the PR2 URDF).
inline constexpr std::uintmax_t kMaxTextInputBytes = 16u << 20;

/// Checks that `path` names a regular file (after symlinks) of at most `max_bytes`, and returns
/// its size. @throws std::runtime_error "PATH: WHAT: ..." naming the kind of file found (missing,
/// directory, FIFO, device, socket) or the size and the bound.
std::uintmax_t CheckInputFile(const std::filesystem::path& path, std::uintmax_t max_bytes,
                              const std::string& what);

/// CheckInputFile, then the whole file. @throws std::runtime_error as CheckInputFile, or when the
/// read fails.
std::string ReadInputFile(const std::filesystem::path& path, std::uintmax_t max_bytes,
                          const std::string& what);

}  // namespace vantage
