// Running the project's matplotlib scripts (tools/*.py) from the `vantage` program. They use
// Debian's python3-matplotlib, so they run under /usr/bin/python3 whatever python is on PATH.

#include <sys/wait.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <filesystem>
#include <stdexcept>

#include "tools/vantage/command.h"

namespace vantage::tools {

int RunPythonTool(const std::string& script, const std::vector<std::string>& args) {
  const std::filesystem::path path = std::filesystem::path(VANTAGE_SOURCE_DIR) / "tools" / script;
  if (!std::filesystem::is_regular_file(path)) {
    throw std::runtime_error("plot script not found: " + path.string());
  }
  std::vector<std::string> argv{"/usr/bin/python3", path.string()};
  argv.insert(argv.end(), args.begin(), args.end());
  std::vector<char*> cargv;
  for (std::string& a : argv) cargv.push_back(a.data());
  cargv.push_back(nullptr);
  const pid_t pid = ::fork();
  if (pid < 0) throw std::runtime_error(std::string("fork failed: ") + std::strerror(errno));
  if (pid == 0) {
    ::execv(cargv[0], cargv.data());
    ::_exit(127);
  }
  int status = 0;
  ::waitpid(pid, &status, 0);
  if (!WIFEXITED(status) || WEXITSTATUS(status) != 0) {
    throw std::runtime_error(script + " failed (exit status " +
                             std::to_string(WIFEXITED(status) ? WEXITSTATUS(status) : -1) +
                             "); is python3-matplotlib installed (tools/setup.sh)?");
  }
  return kExitOk;
}

}  // namespace vantage::tools
