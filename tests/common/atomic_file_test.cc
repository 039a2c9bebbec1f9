#include "common/atomic_file.h"

#include <gtest/gtest.h>
#include <unistd.h>

#include <fstream>
#include <sstream>
#include <stdexcept>

namespace vantage::common {
namespace {

class AtomicFileTest : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = std::filesystem::temp_directory_path() /
           ("vantage_atomic_" + std::to_string(::getpid()) + "_" +
            ::testing::UnitTest::GetInstance()->current_test_info()->name());
    std::filesystem::create_directories(dir_);
  }
  void TearDown() override { std::filesystem::remove_all(dir_); }
  static std::string Read(const std::filesystem::path& path) {
    std::ifstream in(path);
    std::stringstream s;
    s << in.rdbuf();
    return s.str();
  }
  int FilesIn() const {
    int n = 0;
    for ([[maybe_unused]] const auto& e : std::filesystem::directory_iterator(dir_)) ++n;
    return n;
  }
  std::filesystem::path dir_;
};

TEST_F(AtomicFileTest, WritesAndReplaces) {
  const auto path = dir_ / "episode.json";
  WriteFileAtomically(path, "first");
  EXPECT_EQ(Read(path), "first");
  WriteFileAtomically(path, std::string(100000, 'x'));
  EXPECT_EQ(Read(path).size(), 100000U);
  EXPECT_EQ(FilesIn(), 1);  // no temporary left behind
}

TEST_F(AtomicFileTest, MissingDirectoryIsAnErrorNamingThePath) {
  const auto path = dir_ / "no" / "such" / "out.json";
  try {
    WriteFileAtomically(path, "x");
    FAIL() << "expected an error";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find(path.string()), std::string::npos) << e.what();
  }
}

TEST_F(AtomicFileTest, UnwritableDirectoryLeavesTheOldFile) {
  if (::geteuid() == 0) GTEST_SKIP() << "root ignores directory permissions";
  const auto path = dir_ / "out.json";
  WriteFileAtomically(path, "old");
  std::filesystem::permissions(
      dir_, std::filesystem::perms::owner_read | std::filesystem::perms::owner_exec);
  EXPECT_THROW(WriteFileAtomically(path, "new"), std::runtime_error);
  std::filesystem::permissions(dir_, std::filesystem::perms::owner_all);
  EXPECT_EQ(Read(path), "old");
}

TEST_F(AtomicFileTest, TargetThatIsADirectoryFailsCleanly) {
  const auto path = dir_ / "taken";
  std::filesystem::create_directories(path / "child");
  EXPECT_THROW(WriteFileAtomically(path, "x"), std::runtime_error);
  EXPECT_EQ(FilesIn(), 1);  // only the directory; the temporary was removed
}

}  // namespace
}  // namespace vantage::common
