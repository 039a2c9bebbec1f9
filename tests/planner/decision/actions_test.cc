#include "planner/decision/actions.h"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

namespace vantage::planner {
namespace {

constexpr double kPi = std::numbers::pi;

TEST(SensorOrigin, FollowsTheDocumentedRig) {
  SensorRigParams rig;
  rig.base_circle_radius_m = 1.2;
  // θ = 0: the base stands at (1.2, 0) facing −x; the laser is 0.0489 m towards the table.
  const Eigen::Vector3d s0 = SensorOrigin({0.0, 0.0}, rig);
  EXPECT_NEAR(s0.x(), 1.2 - 0.0489, 1e-15);
  EXPECT_NEAR(s0.y(), 0.0, 1e-15);
  EXPECT_NEAR(s0.z(), 1.0477, 1e-15);
  // θ = π/2 with the torso up 0.3 m and a table centre off the origin.
  rig.table_center_xy_W = Eigen::Vector2d(0.5, -0.25);
  const Eigen::Vector3d s1 = SensorOrigin({kPi / 2, 0.3}, rig);
  EXPECT_NEAR(s1.x(), 0.5, 1e-15);
  EXPECT_NEAR(s1.y(), -0.25 + 1.2 - 0.0489, 1e-15);
  EXPECT_NEAR(s1.z(), 1.0477 + 0.3, 1e-15);
  // A lateral offset is along the base +y axis, which at θ = 0 is −y in W.
  rig.table_center_xy_W.setZero();
  rig.laser_lateral_m = 0.1;
  EXPECT_NEAR(SensorOrigin({0.0, 0.0}, rig).y(), -0.1, 1e-15);
  EXPECT_NEAR(BaseOrigin({kPi, 0.0}, rig).x(), -1.2, 1e-15);
}

TEST(ActionCost, IsEquationTen) {
  CostParams c;
  c.c_theta_per_rad = 2.0;
  c.c_h_per_m = 10.0;
  c.c_0 = 0.5;
  EXPECT_DOUBLE_EQ(ActionCost({0.0, 0.1}, {0.4, 0.3}, c), 2.0 * 0.4 + 10.0 * 0.2 + 0.5);
  EXPECT_DOUBLE_EQ(ActionCost({0.4, 0.3}, {0.0, 0.1}, c), 2.0 * 0.4 + 10.0 * 0.2 + 0.5);
  EXPECT_DOUBLE_EQ(ActionCost({1.0, 0.0}, {1.0, 0.0}, c), 0.5);
  // Δθ is the shortest rotation: from 3.0 to −3.0 rad is 2π − 6 rad.
  EXPECT_NEAR(ActionCost({3.0, 0.0}, {-3.0, 0.0}, c), 2.0 * (2 * kPi - 6.0) + 0.5, 1e-12);
}

TEST(ActionGrid, BaseMajorAroundTheStart) {
  ActionGridParams g;
  g.base_step_rad = 0.2;
  g.base_steps_each_side = 1;
  g.torso_levels_m = {0.0, 0.15, 0.5};  // 0.5 is above the torso limit: dropped
  const auto views = MakeActionGrid(g, {1.0, 0.0});
  ASSERT_EQ(views.size(), 6u);
  EXPECT_DOUBLE_EQ(views[0].base_angle_rad, 0.8);
  EXPECT_DOUBLE_EQ(views[0].torso_m, 0.0);
  EXPECT_DOUBLE_EQ(views[1].base_angle_rad, 0.8);
  EXPECT_DOUBLE_EQ(views[1].torso_m, 0.15);
  EXPECT_DOUBLE_EQ(views[2].base_angle_rad, 1.0);
  EXPECT_NEAR(views[5].base_angle_rad, 1.2, 1e-15);
  // Angles wrap.
  const auto wrapped = MakeActionGrid(g, {kPi - 0.1, 0.0});
  EXPECT_NEAR(wrapped[4].base_angle_rad, -kPi + 0.1, 1e-12);
  // No usable torso level: no action.
  g.torso_levels_m = {0.4, -0.1};
  EXPECT_TRUE(MakeActionGrid(g, {0.0, 0.0}).empty());
  EXPECT_TRUE(BreadthFirstOrder(g, {0.0, 0.0}).empty());
}

TEST(BreadthFirstOrder, IsTheDocumentedOrder) {
  ActionGridParams g;
  g.base_steps_each_side = 2;
  g.torso_levels_m = {0.0, 0.1};
  // Grid indices: (k + 2) * 2 + level; the start is (k = 0, level 0) = 4.
  const auto order = BreadthFirstOrder(g, {0.3, 0.0});
  // Depth 0: start 4. Depth 1: base+1 (6), base−1 (2), torso+1 (5). From 6: base+1 (8),
  // torso+1 (7); from 2: base−1 (0), torso+1 (3); depth 3: from 8: 9; from 0: 1.
  const std::vector<int> expected = {4, 6, 2, 5, 8, 7, 0, 3, 9, 1};
  EXPECT_EQ(order, expected);
  // The start level is the one nearest the start's torso height.
  EXPECT_EQ(BreadthFirstOrder(g, {0.3, 0.09}).front(), 5);
}

TEST(SameView, WrapsAngles) {
  EXPECT_TRUE(SameView({kPi, 0.1}, {-kPi, 0.1}));
  EXPECT_FALSE(SameView({0.0, 0.1}, {0.0, 0.2}));
}

}  // namespace
}  // namespace vantage::planner
