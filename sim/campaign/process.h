#pragma once
/// @file
/// Child processes of the campaign runner and the Slurm front end: one fork helper for both the
/// episode workers (their own process group, killed with their parent, output to a log file) and
/// the Slurm clients (sbatch, squeue: output captured through a pipe).

#include <sys/types.h>

#include <filesystem>
#include <functional>
#include <string>
#include <vector>

namespace vantage::sim {

/// How a child is set up between fork and its body.
struct ChildOptions {
  /// stdout and stderr go to this file (created, truncated) when not empty ...
  std::filesystem::path output_file;
  /// ... else to this descriptor when ≥ 0 (e.g. a pipe's write end), else they are inherited.
  int output_fd = -1;
  /// Its own process group (so that killing -pid ends all it started) and SIGKILL when the
  /// parent dies (so that a killed campaign leaves no worker behind).
  bool own_group = false;
};

/// Forks; the child sets SIGINT, SIGTERM and SIGHUP back to their default action (unless
/// ignored), sets itself up as `options` says (stdin from /dev/null, every descriptor
/// above 2 closed), runs `body` and exits with its value (127 when it throws). Standard streams
/// are flushed before the fork so the child repeats nothing buffered. Returns the child's pid.
/// The caller must be single-threaded. @throws std::runtime_error when fork fails.
pid_t StartChild(const ChildOptions& options, const std::function<int()>& body);

/// StartChild with a body that execs `argv` (argv[0] looked up on PATH when it has no '/'); a
/// failed exec prints "cannot run PROGRAM: why" to the child's output and exits 127.
pid_t SpawnProcess(const std::vector<std::string>& argv, const ChildOptions& options);

/// What a captured run returned.
struct Captured {
  int status = -1;     ///< exit status, or -1 when killed by a signal
  std::string output;  ///< stdout and stderr together
};

/// Runs `argv` (looked up on PATH) to completion with stdin from /dev/null, capturing its
/// output. @throws std::runtime_error when it cannot be started at all.
Captured RunCapture(const std::vector<std::string>& argv);

/// The whole content of a file. @throws std::runtime_error naming it when it cannot be read.
std::string ReadTextFile(const std::filesystem::path& path);

}  // namespace vantage::sim
