#pragma once
// What `vantage campaign` and `vantage report` share to run episodes: the vantage executable,
// the test-only worker override, the usable cores, and `vantage episode` run inside a forked
// worker.

#include <string>
#include <vector>

namespace vantage::tools {

/// The running vantage executable (/proc/self/exe). @throws std::runtime_error.
std::string SelfExe();

/// VANTAGE_CAMPAIGN_WORKER (test-only: a program that replaces `vantage episode`) as an absolute
/// path, or "" when unset. @throws std::runtime_error when it is not an executable file.
std::string WorkerOverride();

/// The cores this process may run on (its affinity mask: a Slurm task's allocation, say).
int UsableCores();

/// `vantage episode ARGV...` inside a forked worker (argv[0] is the program, argv[1] "episode"):
/// the very parser and action of that command, so its episode.json is the one `vantage episode`
/// writes.
int RunEpisodeCommand(const std::vector<std::string>& argv);

}  // namespace vantage::tools
