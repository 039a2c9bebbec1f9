// The near table and the cloud operations, cross-checked against brute force on seeded random
// data.
#include "planner/perception/near_table.h"

#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <cmath>
#include <limits>
#include <numbers>
#include <random>

#include "planner/perception/cloud_ops.h"
#include "tests/common/random_points.h"

namespace vantage::planner::perception {
namespace {

using vantage::testing::RandomPoints;

// The near table by its definition: per cell within reach of some point, the point nearest the
// cell's centre (squared distances compared as floats, ties to the lower index); the table's
// origin is the points' lower corner less the reach.
TEST(NearTable, HoldsTheNearestPointToEachCellCentre) {
  for (const std::uint64_t seed : {3u, 4u}) {
    // Clumped points (a template's surface is far from uniform), some exactly duplicated.
    std::vector<Eigen::Vector3d> points = RandomPoints(150, 0.03, seed);
    for (int i = 0; i < 40; ++i) points.push_back(points[static_cast<size_t>(i) * 3]);
    const double cell = 0.004, reach = 0.02;
    const common::PointGrid grid(points, cell, {.reach_m = reach});
    const NearTable table(grid, cell, reach);
    Eigen::Vector3d lo = grid.points().front();
    for (const auto& p : grid.points()) lo = lo.cwiseMin(p);
    const Eigen::Vector3d origin = lo - Eigen::Vector3d::Constant(reach);
    std::mt19937_64 rng(seed + 10);
    std::uniform_real_distribution<double> u(-0.06, 0.06);
    int found = 0, empty = 0;
    for (int trial = 0; trial < 4000; ++trial) {
      const Eigen::Vector3d q(u(rng), u(rng), 0.4 * u(rng));
      const Eigen::Array3d f = ((q - origin) / cell).array().floor();
      if ((f < 0.0).any()) continue;
      const Eigen::Vector3d centre = origin + cell * (f + 0.5).matrix();
      int best = -1;
      float best_d2 = std::numeric_limits<float>::infinity();
      for (int i = 0; i < static_cast<int>(grid.size()); ++i) {
        const double d2 = (centre - grid.points()[i]).squaredNorm();
        if (d2 <= reach * reach && static_cast<float>(d2) < best_d2) {
          best_d2 = static_cast<float>(d2);
          best = i;
        }
      }
      const int got = table.Lookup(q);
      if (got < 0 && best >= 0) {
        ADD_FAILURE() << "trial " << trial << ": the table has no point for a cell in reach";
        continue;
      }
      if (got >= 0) {
        EXPECT_EQ(got, best) << "trial " << trial;
      }
      (best >= 0 ? found : empty) += 1;
    }
    EXPECT_GT(found, 500);
    EXPECT_GT(empty, 100);
  }
}

TEST(CloudOps, VoxelCentroidsAverageEachVoxel) {
  const std::vector<Eigen::Vector3d> pts = {
      {0.001, 0.001, 0.001}, {0.003, 0.003, 0.003}, {0.011, 0, 0}};
  const auto out = VoxelCentroids(pts, 0.01);
  ASSERT_EQ(out.size(), 2u);
  EXPECT_TRUE(out[0].isApprox(Eigen::Vector3d(0.002, 0.002, 0.002)));
  EXPECT_TRUE(out[1].isApprox(Eigen::Vector3d(0.011, 0, 0)));
  const auto reps = VoxelRepresentatives(pts, 0.01);
  ASSERT_EQ(reps.size(), 2u);
  EXPECT_EQ(reps[1], 2);
}

TEST(CloudOps, NormalsOfAPlaneFaceTheViewpoint) {
  std::vector<Eigen::Vector3d> pts;
  for (int i = 0; i < 20; ++i) {
    for (int j = 0; j < 20; ++j) pts.emplace_back(0.005 * i, 0.005 * j, 0.3);
  }
  const auto n = EstimateNormals(pts, 0.012, {Eigen::Vector3d(0, 0, 2)});
  for (const auto& v : n) EXPECT_NEAR(v.z(), 1.0, 1e-9);
  const auto down = EstimateNormals(pts, 0.012, {Eigen::Vector3d(0, 0, -2)});
  for (const auto& v : down) EXPECT_NEAR(v.z(), -1.0, 1e-9);
  const Eigen::Vector4d plane = FitPlane(pts);
  EXPECT_NEAR(std::abs(plane.z()), 1.0, 1e-12);
  EXPECT_NEAR(plane(3) / plane.z(), -0.3, 1e-12);
}

TEST(CloudOps, HullDistanceAndMinimumAreaRectangle) {
  // A 0.2 × 0.1 rectangle rotated by 30°, filled with points.
  const double angle = std::numbers::pi / 6;
  const Eigen::Rotation2D<double> R(angle);
  std::vector<Eigen::Vector2d> pts;
  for (int i = 0; i <= 40; ++i) {
    for (int j = 0; j <= 20; ++j)
      pts.push_back(R * Eigen::Vector2d(-0.1 + 0.005 * i, -0.05 + 0.005 * j) +
                    Eigen::Vector2d(1, 2));
  }
  const auto hull = ConvexHull(pts);
  EXPECT_EQ(hull.size(), 4u);
  EXPECT_NEAR(SignedDistanceToConvexPolygon(hull, Eigen::Vector2d(1, 2)), -0.05, 1e-12);
  EXPECT_NEAR(
      SignedDistanceToConvexPolygon(hull, R * Eigen::Vector2d(0.13, 0) + Eigen::Vector2d(1, 2)),
      0.03, 1e-12);
  const Rectangle2d rect = MinAreaRectangle(pts);
  EXPECT_TRUE(rect.center.isApprox(Eigen::Vector2d(1, 2), 1e-12));
  const Eigen::Vector2d sorted(std::max(rect.half_extents.x(), rect.half_extents.y()),
                               std::min(rect.half_extents.x(), rect.half_extents.y()));
  EXPECT_NEAR(sorted.x(), 0.1, 1e-12);
  EXPECT_NEAR(sorted.y(), 0.05, 1e-12);
  // The first axis is along a side: 30° modulo 90°.
  EXPECT_NEAR(std::remainder(rect.angle_rad - angle, std::numbers::pi / 2), 0.0, 1e-9);
}

}  // namespace
}  // namespace vantage::planner::perception
