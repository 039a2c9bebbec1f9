#include "sim/campaign/process.h"

#include <fcntl.h>
#include <sys/prctl.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cerrno>
#include <csignal>
#include <cstdio>
#include <cstring>
#include <fstream>
#include <iostream>
#include <sstream>
#include <stdexcept>

namespace vantage::sim {
namespace {

// Closes every descriptor above 2 (the parent's lock, results file and pipes must not live on
// in a worker that is not exec'd).
void CloseDescriptorsAbove2() {
  if (::close_range(3, ~0U, 0) == 0) return;
  const long max_fd = ::sysconf(_SC_OPEN_MAX);  // a kernel without close_range (before 5.9)
  for (int fd = 3; fd < (max_fd > 0 ? max_fd : 1024); ++fd) ::close(fd);
}

}  // namespace

pid_t StartChild(const ChildOptions& options, const std::function<int()>& body) {
  std::cout.flush();
  std::cerr.flush();
  std::fflush(nullptr);
  const pid_t parent = ::getpid();
  const pid_t pid = ::fork();
  if (pid < 0) throw std::runtime_error(std::string("fork failed: ") + std::strerror(errno));
  if (pid == 0) {
    // The campaign's stop handlers (SIGINT, SIGTERM, SIGHUP) are not the child's: it ends on them
    // (one the campaign ignores stays ignored).
    for (const int signal_number : {SIGINT, SIGTERM, SIGHUP}) {
      struct sigaction current {};
      if (::sigaction(signal_number, nullptr, &current) == 0 && current.sa_handler != SIG_IGN) {
        ::signal(signal_number, SIG_DFL);
      }
    }
    if (options.own_group) {
      ::setpgid(0, 0);
      ::prctl(PR_SET_PDEATHSIG, SIGKILL);
      if (::getppid() != parent) ::_exit(127);  // the parent died before prctl
    }
    int out = options.output_fd;
    if (!options.output_file.empty()) {
      out = ::open(options.output_file.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
    }
    if (out >= 0) {
      ::dup2(out, STDOUT_FILENO);
      ::dup2(out, STDERR_FILENO);
    }
    const int devnull = ::open("/dev/null", O_RDONLY);
    if (devnull >= 0) ::dup2(devnull, STDIN_FILENO);
    CloseDescriptorsAbove2();
    int code = 127;
    try {
      code = body();
    } catch (const std::exception& e) {
      std::cerr << "vantage: error: " << e.what() << "\n";
    }
    std::cout.flush();
    std::cerr.flush();
    std::fflush(nullptr);
    ::_exit(code);  // no atexit handlers or static destructors of the parent's state
  }
  if (options.own_group) ::setpgid(pid, pid);  // also here: no race with an early kill(-pid)
  return pid;
}

pid_t SpawnProcess(const std::vector<std::string>& argv, const ChildOptions& options) {
  if (argv.empty()) throw std::runtime_error("SpawnProcess: no program");
  return StartChild(options, [&argv] {
    std::vector<char*> cargv;
    for (const std::string& a : argv) cargv.push_back(const_cast<char*>(a.c_str()));
    cargv.push_back(nullptr);
    ::execvp(cargv[0], cargv.data());
    const std::string msg = std::string("cannot run ") + cargv[0] + ": " + std::strerror(errno);
    (void)!::write(STDERR_FILENO, msg.data(), msg.size());
    return 127;
  });
}

Captured RunCapture(const std::vector<std::string>& argv) {
  int fds[2];
  if (::pipe2(fds, O_CLOEXEC) != 0) {
    throw std::runtime_error(std::string("pipe failed: ") + std::strerror(errno));
  }
  ChildOptions options;
  options.output_fd = fds[1];
  pid_t pid = -1;
  try {
    pid = SpawnProcess(argv, options);
  } catch (...) {
    ::close(fds[0]);
    ::close(fds[1]);
    throw;
  }
  ::close(fds[1]);
  Captured c;
  char buffer[4096];
  for (;;) {
    const ssize_t n = ::read(fds[0], buffer, sizeof buffer);
    if (n < 0 && errno == EINTR) continue;
    if (n <= 0) break;
    c.output.append(buffer, static_cast<std::size_t>(n));
  }
  ::close(fds[0]);
  int status = 0;
  while (::waitpid(pid, &status, 0) < 0 && errno == EINTR) {
  }
  c.status = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  return c;
}

std::string ReadTextFile(const std::filesystem::path& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw std::runtime_error("cannot read " + path.string());
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

}  // namespace vantage::sim
