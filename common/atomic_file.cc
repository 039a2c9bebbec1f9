#include "common/atomic_file.h"

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <stdexcept>
#include <string>
#include <system_error>

namespace vantage::common {

void WriteFileAtomically(const std::filesystem::path& path, std::string_view contents) {
  const std::filesystem::path dir =
      path.has_parent_path() ? path.parent_path() : std::filesystem::path(".");
  if (!std::filesystem::is_directory(dir)) {
    throw std::runtime_error("cannot write " + path.string() + ": directory " + dir.string() +
                             " does not exist");
  }
  // Built piecewise: GCC 12 at -O3 raises a false -Wrestrict on `"." + std::string`.
  std::string temp = dir.string();
  temp.append("/.").append(path.filename().string()).append(".tmpXXXXXX");
  // mkstemp: a random name, created with O_CREAT | O_EXCL, so neither an existing file nor a
  // symlink planted at a guessable name is ever opened; rename(2) then replaces `path` itself
  // (a symlink there is replaced, not followed).
  const int fd = ::mkstemp(temp.data());
  if (fd < 0) {
    throw std::system_error(errno, std::generic_category(), "cannot write " + path.string());
  }
  auto fail = [&](const char* what) {
    const int error = errno;
    ::close(fd);
    ::unlink(temp.c_str());
    throw std::system_error(error, std::generic_category(),
                            "cannot write " + path.string() + ": " + what);
  };
  std::size_t written = 0;
  while (written < contents.size()) {
    const ssize_t n = ::write(fd, contents.data() + written, contents.size() - written);
    if (n < 0) {
      if (errno == EINTR) continue;
      fail("write");
    }
    written += static_cast<std::size_t>(n);
  }
  if (::fchmod(fd, 0644) != 0) fail("chmod");
  if (::fsync(fd) != 0) fail("fsync");
  if (::close(fd) != 0) {
    const int error = errno;
    ::unlink(temp.c_str());
    throw std::system_error(error, std::generic_category(),
                            "cannot write " + path.string() + ": close");
  }
  if (::rename(temp.c_str(), path.c_str()) != 0) {
    const int error = errno;
    ::unlink(temp.c_str());
    throw std::system_error(error, std::generic_category(),
                            "cannot write " + path.string() + ": rename");
  }
}

}  // namespace vantage::common
