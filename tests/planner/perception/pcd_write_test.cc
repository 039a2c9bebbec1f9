#include "planner/perception/pcd_write.h"

#include <gtest/gtest.h>
#include <pcl/point_types.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <sstream>

#include "planner/objects/object_database.h"

namespace vantage::planner {
namespace {

class PcdWriteTest : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = std::filesystem::temp_directory_path() /
           ("vantage_pcd_write_" + std::to_string(::getpid()) + "_" +
            ::testing::UnitTest::GetInstance()->current_test_info()->name());
    std::filesystem::remove_all(dir_);
    std::filesystem::create_directories(dir_);
  }
  void TearDown() override { std::filesystem::remove_all(dir_); }
  static std::string Read(const std::filesystem::path& path) {
    std::ifstream in(path, std::ios::binary);
    std::stringstream s;
    s << in.rdbuf();
    return s.str();
  }
  static pcl::PointCloud<pcl::PointXYZLNormal> Cloud(int n) {
    pcl::PointCloud<pcl::PointXYZLNormal> cloud;
    for (int i = 0; i < n; ++i) {
      pcl::PointXYZLNormal q;
      q.x = 0.25F * static_cast<float>(i);
      q.y = -0.5F;
      q.z = 1e-3F * static_cast<float>(i * i);
      q.normal_x = 0.0F;
      q.normal_y = 0.0F;
      q.normal_z = 1.0F;
      q.curvature = 0.0F;
      q.label = static_cast<std::uint32_t>(i % 3);
      cloud.push_back(q);
    }
    cloud.width = static_cast<std::uint32_t>(cloud.size());
    cloud.height = 1;
    return cloud;
  }
  std::filesystem::path dir_;
};

TEST_F(PcdWriteTest, BytesAreThoseOfPclsOwnWriter) {
  pcl::PCDWriter writer;
  const auto cloud = Cloud(7);
  ASSERT_EQ(writer.writeBinary((dir_ / "pcl.pcd").string(), cloud), 0);
  EXPECT_TRUE(PcdFileBytes(cloud) == Read(dir_ / "pcl.pcd"));
  const auto empty = Cloud(0);  // PCL writes no binary empty cloud; its ASCII form
  ASSERT_EQ(writer.writeASCII((dir_ / "pcl_empty.pcd").string(), empty), 0);
  EXPECT_EQ(PcdFileBytes(empty), Read(dir_ / "pcl_empty.pcd"));
}

TEST_F(PcdWriteTest, NeverWritesThroughASymlink) {
  const std::filesystem::path victim = dir_ / "victim.txt";
  std::ofstream(victim) << "precious";
  const std::filesystem::path out = dir_ / "cloud.pcd";
  // Links at the names a writer might use for its temporary, and at the target itself.
  std::filesystem::create_symlink(victim, out.string() + ".tmp");
  std::filesystem::create_symlink(victim, dir_ / ".cloud.pcd.tmp");
  WritePcdAtomically(out, Cloud(3));
  EXPECT_EQ(Read(victim), "precious");
  EXPECT_TRUE(Read(out) == PcdFileBytes(Cloud(3)));
  std::filesystem::remove(out);
  std::filesystem::create_symlink(victim, out);
  WritePcdAtomically(out, Cloud(3));
  EXPECT_EQ(Read(victim), "precious");
  EXPECT_FALSE(std::filesystem::is_symlink(out));  // the link was replaced, not followed
}

TEST_F(PcdWriteTest, TemplateCloudWriterFollowsNoSymlink) {
  const std::filesystem::path victim = dir_ / "victim.txt";
  std::ofstream(victim) << "precious";
  const std::filesystem::path out = dir_ / "template.pcd";
  std::filesystem::create_symlink(victim, out.string() + ".tmp");
  TemplateCloud cloud;
  cloud.p_O = {{0.25, -0.5, 1.0}};
  cloud.n_O = {{0.0, 0.0, 1.0}};
  cloud.label = {0};
  WriteTemplateCloud(cloud, out);
  EXPECT_EQ(Read(victim), "precious");
  EXPECT_EQ(ReadTemplateCloud(out).p_O, cloud.p_O);
}

}  // namespace
}  // namespace vantage::planner
