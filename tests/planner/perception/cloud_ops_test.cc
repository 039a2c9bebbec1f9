#include "planner/perception/cloud_ops.h"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <stdexcept>
#include <vector>

namespace vantage::planner::perception {
namespace {

// Before: voxel keys packed into a fixed 2^20 span per axis, so two points 4.2 km apart in x
// (at 4 mm voxels) wrapped onto the same key as a point 6 mm away in y and were averaged into one
// centroid; a point at 1e30 m converted out of the int64 range (undefined behaviour).
TEST(VoxelCentroids, DistinctVoxelsStayDistinctAtAnyDistance) {
  const double v = 0.004;
  const Eigen::Vector3d far((1048576.0 + 0.5) * v, 0.5 * v, 0.5 * v);
  const Eigen::Vector3d near(0.5 * v, 1.5 * v, 0.5 * v);
  const std::vector<Eigen::Vector3d> out = VoxelCentroids({far, near}, v);
  ASSERT_EQ(out.size(), 2U);
  EXPECT_EQ(out[0], far);  // voxels sorted by (z, y, x): far is (2^20, 0, 0), near (0, 1, 0)
  EXPECT_EQ(out[1], near);
  EXPECT_EQ(VoxelRepresentatives({far, near}, v).size(), 2U);

  const std::vector<Eigen::Vector3d> huge = VoxelCentroids(
      {Eigen::Vector3d(1e30, 0, 0), Eigen::Vector3d(0, 0, 0), Eigen::Vector3d(-1e30, 1e30, -1e30)},
      v);
  ASSERT_EQ(huge.size(), 3U);
  for (const Eigen::Vector3d& p : huge) EXPECT_TRUE(p.allFinite());
}

TEST(VoxelCentroids, KeepsTheOrderOfAnOrdinaryCloud) {
  // (z, y, x) order, ties by input order: the order the former packed keys gave.
  const std::vector<Eigen::Vector3d> pts = {
      {0.011, 0, 0}, {0, 0.011, 0}, {0, 0, 0.011}, {0.001, 0.001, 0.001}, {-0.011, 0, 0}};
  const std::vector<Eigen::Vector3d> out = VoxelCentroids(pts, 0.01);
  ASSERT_EQ(out.size(), 5U);
  EXPECT_EQ(out[0], pts[4]);
  EXPECT_EQ(out[1], pts[3]);
  EXPECT_EQ(out[2], pts[0]);
  EXPECT_EQ(out[3], pts[1]);
  EXPECT_EQ(out[4], pts[2]);
}

TEST(VoxelCentroids, RefusesANonFiniteVoxelSize) {
  const std::vector<Eigen::Vector3d> pts = {{0, 0, 0}};
  EXPECT_THROW(VoxelCentroids(pts, std::numeric_limits<double>::quiet_NaN()),
               std::invalid_argument);
  EXPECT_THROW(VoxelRepresentatives(pts, std::numeric_limits<double>::infinity()),
               std::invalid_argument);
  EXPECT_EQ(VoxelCentroids(pts, 0.0).size(), 1U);   // 0: every point kept
  EXPECT_EQ(VoxelCentroids(pts, -1.0).size(), 1U);  // as before: <= 0 keeps every point
}

}  // namespace
}  // namespace vantage::planner::perception
