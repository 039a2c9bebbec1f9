#include "planner/core/pose.h"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <numbers>

namespace vantage::planner {
namespace {

constexpr double kPi = std::numbers::pi;

TEST(WrapAngle, LeavesInRangeValuesUnchanged) {
  EXPECT_EQ(WrapAngle(0.0), 0.0);
  EXPECT_EQ(WrapAngle(1.25), 1.25);
  EXPECT_EQ(WrapAngle(-kPi), -kPi);
  EXPECT_EQ(WrapAngle(std::nextafter(kPi, 0.0)), std::nextafter(kPi, 0.0));
}

TEST(WrapAngle, MapsPiToMinusPi) {
  EXPECT_EQ(WrapAngle(kPi), -kPi);
  EXPECT_DOUBLE_EQ(WrapAngle(3.0 * kPi), -kPi);
}

TEST(WrapAngle, WrapsWholeTurns) {
  EXPECT_DOUBLE_EQ(WrapAngle(2.0 * kPi + 0.5), 0.5);
  EXPECT_DOUBLE_EQ(WrapAngle(-2.0 * kPi - 0.5), -0.5);
  EXPECT_NEAR(WrapAngle(100.0 * kPi + 0.25), 0.25, 1e-12);
  EXPECT_DOUBLE_EQ(WrapAngle(1.5 * kPi), -0.5 * kPi);
}

TEST(WrapAngle, PropagatesNan) {
  EXPECT_TRUE(std::isnan(WrapAngle(std::numeric_limits<double>::quiet_NaN())));
}

TEST(AngleDifference, TakesTheShortWayAcrossPi) {
  EXPECT_DOUBLE_EQ(AngleDifference(-3.0, 3.0), 2.0 * kPi - 6.0);
  EXPECT_DOUBLE_EQ(AngleDifference(0.2, 0.6), -0.4);
}

TEST(PlanarPose, ToIsometryHasExactQuarterTurn) {
  const Eigen::Isometry3d X = ToIsometry(PlanarPose{1.0, -2.0, kPi / 2.0}, 0.75);
  const Eigen::Vector3d p = X * Eigen::Vector3d(1.0, 0.0, 0.0);
  EXPECT_NEAR(p.x(), 1.0, 1e-15);
  EXPECT_NEAR(p.y(), -1.0, 1e-15);
  EXPECT_DOUBLE_EQ(p.z(), 0.75);
}

TEST(PlanarPose, RoundTripsThroughIsometry) {
  const PlanarPose pose{0.3, -0.1, -2.5};
  const PlanarPose back = ToPlanarPose(ToIsometry(pose, 0.9));
  EXPECT_DOUBLE_EQ(back.x_m, 0.3);
  EXPECT_DOUBLE_EQ(back.y_m, -0.1);
  EXPECT_NEAR(back.yaw_rad, -2.5, 1e-15);
}

TEST(PlanarPose, YawIgnoresRollAboutX) {
  // A mug lying on its side: roll by 90° about x, then yaw 0.7 about z.
  const Eigen::Matrix3d R = (Eigen::AngleAxisd(0.7, Eigen::Vector3d::UnitZ()) *
                             Eigen::AngleAxisd(kPi / 2.0, Eigen::Vector3d::UnitX()))
                                .toRotationMatrix();
  EXPECT_NEAR(YawOf(R), 0.7, 1e-15);
}

TEST(PlanarPose, YawIsDefinedWhenXAxisIsVertical) {
  // Pitch by -90° about y sends x to +z; then yaw 0.4 about z.
  const Eigen::Matrix3d R = (Eigen::AngleAxisd(0.4, Eigen::Vector3d::UnitZ()) *
                             Eigen::AngleAxisd(-kPi / 2.0, Eigen::Vector3d::UnitY()))
                                .toRotationMatrix();
  EXPECT_NEAR(YawOf(R), 0.4, 1e-12);
}

}  // namespace
}  // namespace vantage::planner
