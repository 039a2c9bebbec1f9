#include "planner/core/input_file.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>
#include <sys/stat.h>

#include <filesystem>
#include <fstream>
#include <stdexcept>

namespace vantage {
namespace {

using ::testing::HasSubstr;
using ::testing::ThrowsMessage;

std::filesystem::path TempDir() {
  const std::filesystem::path dir =
      std::filesystem::path(VANTAGE_BINARY_DIR) / "test_output" / "input_file";
  std::filesystem::create_directories(dir);
  return dir;
}

TEST(InputFile, ReadsARegularFileWithinItsBound) {
  const std::filesystem::path path = TempDir() / "ten.txt";
  std::ofstream(path) << "0123456789";
  EXPECT_EQ(ReadInputFile(path, 10, "text"), "0123456789");
  EXPECT_THAT([&] { ReadInputFile(path, 9, "scene file"); },
              ThrowsMessage<std::runtime_error>(
                  HasSubstr("ten.txt: scene file: 10 bytes, more than the 9 this reader accepts")));
}

TEST(InputFile, RefusesWhatIsNotARegularFile) {
  EXPECT_THAT([&] { ReadInputFile(TempDir() / "absent", 10, "scene file"); },
              ThrowsMessage<std::runtime_error>(HasSubstr("absent: scene file: file not found")));
  EXPECT_THAT([&] { ReadInputFile(TempDir(), 10, "scene file"); },
              ThrowsMessage<std::runtime_error>(HasSubstr("is a directory")));
  EXPECT_THAT([&] { ReadInputFile("/dev/zero", 10, "scene file"); },
              ThrowsMessage<std::runtime_error>(HasSubstr("/dev/zero: scene file: is a device")));
  const std::filesystem::path fifo = TempDir() / "fifo";
  std::filesystem::remove(fifo);
  ASSERT_EQ(mkfifo(fifo.c_str(), 0600), 0);
  EXPECT_THAT([&] { ReadInputFile(fifo, 10, "scene file"); },
              ThrowsMessage<std::runtime_error>(HasSubstr("is a FIFO")));
  std::filesystem::remove(fifo);
}

}  // namespace
}  // namespace vantage
