// Helpers of `vantage campaign` and `vantage report` (campaign_worker.h).

#include "tools/vantage/campaign_worker.h"

#include <sched.h>
#include <unistd.h>

#include <algorithm>
#include <cstdlib>
#include <filesystem>
#include <stdexcept>

#include "tools/vantage/command.h"

namespace vantage::tools {

std::string SelfExe() {
  std::error_code ec;
  const auto path = std::filesystem::read_symlink("/proc/self/exe", ec);
  if (ec) throw std::runtime_error("cannot find the vantage executable: " + ec.message());
  return path.string();
}

std::string WorkerOverride() {
  const char* worker = std::getenv("VANTAGE_CAMPAIGN_WORKER");
  if (worker == nullptr || *worker == '\0') return "";
  const std::filesystem::path path = std::filesystem::absolute(worker);
  if (!std::filesystem::is_regular_file(path) || ::access(path.c_str(), X_OK) != 0) {
    throw std::runtime_error("VANTAGE_CAMPAIGN_WORKER: " + path.string() +
                             " is not an executable file");
  }
  return path.string();
}

int UsableCores() {
  cpu_set_t set;
  CPU_ZERO(&set);
  if (::sched_getaffinity(0, sizeof set, &set) == 0 && CPU_COUNT(&set) > 0) return CPU_COUNT(&set);
  return std::max(1, static_cast<int>(::sysconf(_SC_NPROCESSORS_ONLN)));
}

int RunEpisodeCommand(const std::vector<std::string>& argv) {
  CLI::App app{"vantage"};
  app.name("vantage");
  app.require_subcommand(1);
  Action action;
  AddEpisodeCommand(app, action);
  return ParseAndRun(app, action, std::vector<std::string>(argv.rbegin(), argv.rend() - 1));
}

}  // namespace vantage::tools
