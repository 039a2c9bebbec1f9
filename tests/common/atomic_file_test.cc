#include "common/atomic_file.h"

#include <gtest/gtest.h>
#include <unistd.h>

#include <fstream>
#include <sstream>
#include <stdexcept>
#include <system_error>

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

TEST_F(AtomicFileTest, NoSymlinkIsFollowed) {
  const auto victim = dir_ / "victim.txt";
  std::ofstream(victim) << "precious";
  const auto path = dir_ / "out.json";
  // Links planted at the names a writer with a predictable temporary would use ...
  std::filesystem::create_symlink(victim, path.string() + ".tmp");
  std::filesystem::create_symlink(victim, dir_ / ".out.json.tmp");
  WriteFileAtomically(path, "new");
  EXPECT_EQ(Read(victim), "precious");
  EXPECT_EQ(Read(path), "new");
  // ... and at the target itself: replaced by the file, its target left alone.
  std::filesystem::remove(path);
  std::filesystem::create_symlink(victim, path);
  WriteFileAtomically(path, "newer");
  EXPECT_FALSE(std::filesystem::is_symlink(path));
  EXPECT_EQ(Read(path), "newer");
  EXPECT_EQ(Read(victim), "precious");
}

TEST_F(AtomicFileTest, FailuresCarryTheirErrno) {
  // /proc takes no new file, not even from root.
  try {
    WriteFileAtomically("/proc/vantage_atomic_test.json", "x");
    FAIL() << "expected an error";
  } catch (const std::system_error& e) {
    EXPECT_NE(e.code().value(), 0);
    EXPECT_NE(std::string(e.what()).find("/proc/vantage_atomic_test.json"), std::string::npos);
  }
}

}  // namespace
}  // namespace vantage::common
