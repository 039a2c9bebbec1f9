#include "planner/core/input_file.h"

#include <fstream>
#include <stdexcept>
#include <system_error>

namespace vantage {

std::uintmax_t CheckInputFile(const std::filesystem::path& path, std::uintmax_t max_bytes,
                              const std::string& what) {
  namespace fs = std::filesystem;
  std::error_code ec;
  const fs::file_status status = fs::status(path, ec);
  const std::string name = path.string() + ": " + what;
  switch (status.type()) {
    case fs::file_type::regular:
      break;
    case fs::file_type::not_found:
      throw std::runtime_error(name + ": file not found");
    case fs::file_type::directory:
      throw std::runtime_error(name + ": is a directory, not a file");
    case fs::file_type::fifo:
      throw std::runtime_error(name +
                               ": is a FIFO, not a regular file (refused: it may never end)");
    case fs::file_type::character:
    case fs::file_type::block:
      throw std::runtime_error(name + ": is a device, not a regular file");
    case fs::file_type::socket:
      throw std::runtime_error(name + ": is a socket, not a regular file");
    default:
      throw std::runtime_error(name + ": cannot be read (" +
                               (ec ? ec.message() : std::string("not a regular file")) + ")");
  }
  const std::uintmax_t size = fs::file_size(path, ec);
  if (ec) throw std::runtime_error(name + ": cannot read its size: " + ec.message());
  if (size > max_bytes) {
    throw std::runtime_error(name + ": " + std::to_string(size) + " bytes, more than the " +
                             std::to_string(max_bytes) + " this reader accepts");
  }
  return size;
}

std::string ReadInputFile(const std::filesystem::path& path, std::uintmax_t max_bytes,
                          const std::string& what) {
  const std::uintmax_t size = CheckInputFile(path, max_bytes, what);
  std::ifstream in(path, std::ios::binary);
  if (!in) throw std::runtime_error(path.string() + ": " + what + ": cannot open for reading");
  // Read at most one byte past the size checked: a file that grew since is still refused.
  std::string text(static_cast<std::size_t>(size) + 1, '\0');
  in.read(text.data(), static_cast<std::streamsize>(text.size()));
  if (in.bad()) throw std::runtime_error(path.string() + ": " + what + ": read failed");
  text.resize(static_cast<std::size_t>(in.gcount()));
  if (text.size() > size) {
    throw std::runtime_error(path.string() + ": " + what + ": grew while being read");
  }
  return text;
}

}  // namespace vantage
