#include "planner/perception/pcd_io.h"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <sstream>
#include <stdexcept>

#include "sim/laser/laser.h"
#include "tests/sim/laser/test_scenes.h"

namespace vantage::sim {
namespace {

std::filesystem::path TempDir() {
  const std::filesystem::path dir = std::filesystem::path(VANTAGE_BINARY_DIR) / "test_output";
  std::filesystem::create_directories(dir);
  return dir;
}

std::string Slurp(const std::filesystem::path& path) {
  std::ifstream in(path, std::ios::binary);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

TEST(LabeledPcd, RoundTripsASweepWithOriginsAndLabels) {
  const WorldGeometry geometry = testing::ClutteredTable(5);
  LaserParams params;
  params.lines = 40;
  const auto poses = testing::LaserPoses(testing::BasePose(0.2, 1.0), 0.1, TiltAngles(params));
  const SweepResult sweep = Sweep(geometry, params, poses, 3, 1);
  ASSERT_GT(sweep.scan.p_W.size(), 1000U);
  const std::filesystem::path file = TempDir() / "sweep.pcd";
  planner::WriteLabeledPcd(file, sweep.scan, sweep.hit_body_id);
  EXPECT_FALSE(std::filesystem::exists(file.string() + ".tmp"));
  const planner::LabeledCloud back = planner::ReadLabeledPcd(file);
  ASSERT_EQ(back.p_W.size(), sweep.scan.p_W.size());
  for (std::size_t i = 0; i < back.p_W.size(); ++i) {
    EXPECT_LT((back.p_W[i] - sweep.scan.p_W[i]).norm(), 1e-6);
    EXPECT_LT((back.origin_W[i] - sweep.scan.origin_W[i]).norm(), 1e-6);
    EXPECT_EQ(back.label[i], sweep.hit_body_id[i]);
  }
  // The header names the fields; writing again gives the same bytes.
  const std::string bytes = Slurp(file);
  EXPECT_NE(bytes.find("FIELDS x y z vp_x vp_y vp_z label"), std::string::npos);
  planner::WriteLabeledPcd(file, sweep.scan, sweep.hit_body_id);
  EXPECT_TRUE(Slurp(file) == bytes);
}

TEST(LabeledPcd, WritesAnEmptyCloud) {
  const std::filesystem::path file = TempDir() / "empty.pcd";
  planner::WriteLabeledPcd(file, planner::Scan{}, {});
  EXPECT_TRUE(planner::ReadLabeledPcd(file).p_W.empty());
}

TEST(LabeledPcd, WritesThroughNoSymlinkPlantedAtItsTemporaryOrTarget) {
  const std::filesystem::path dir = TempDir() / "symlinks";
  std::filesystem::remove_all(dir);
  std::filesystem::create_directories(dir);
  const std::filesystem::path victim = dir / "victim.txt";
  std::ofstream(victim) << "precious";
  const std::filesystem::path file = dir / "scan.pcd";
  std::filesystem::create_symlink(victim, file.string() + ".tmp");  // the old predictable name
  planner::Scan scan;
  scan.p_W = {{0.1, 0.2, 0.3}};
  scan.origin_W = {{0.0, 0.0, 1.0}};
  planner::WriteLabeledPcd(file, scan, {4});
  EXPECT_EQ(Slurp(victim), "precious");
  EXPECT_EQ(planner::ReadLabeledPcd(file).label, std::vector<int>{4});
  std::filesystem::remove(file);
  std::filesystem::create_symlink(victim, file);
  planner::WriteLabeledPcd(file, scan, {4});
  EXPECT_EQ(Slurp(victim), "precious");
  EXPECT_FALSE(std::filesystem::is_symlink(file));
  std::filesystem::remove_all(dir);
}

TEST(LabeledPcd, RejectsBadInput) {
  planner::Scan scan;
  scan.p_W = {Eigen::Vector3d::Zero()};
  scan.origin_W = {Eigen::Vector3d::Zero()};
  EXPECT_THROW(planner::WriteLabeledPcd(TempDir() / "bad.pcd", scan, {}), std::invalid_argument);
  EXPECT_THROW(planner::WriteLabeledPcd("/nonexistent-dir/x.pcd", scan, {1}), std::runtime_error);
  EXPECT_THROW(planner::ReadLabeledPcd("/nonexistent-dir/x.pcd"), std::runtime_error);
  const std::filesystem::path junk = TempDir() / "junk.pcd";
  std::ofstream(junk) << "not a pcd\n";
  EXPECT_THROW(planner::ReadLabeledPcd(junk), std::runtime_error);
}

}  // namespace
}  // namespace vantage::sim
