#include "sim/robot/pr2.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "tests/test_support.h"

namespace vantage::sim {
namespace {

const Pr2Model& Pr2() {
  static const Pr2Model model = Pr2Model::LoadDefault();
  return model;
}

TEST(Pr2Test, ProjectModelHasTheFactsSheetKinematics) {
  const RobotModel& robot = Pr2().robot();
  EXPECT_EQ(robot.links()[0].name, "base_footprint");
  const RobotJoint& torso = robot.joints()[static_cast<std::size_t>(Pr2().torso_joint())];
  EXPECT_EQ(torso.type, JointType::kPrismatic);
  EXPECT_DOUBLE_EQ(torso.lower, 0.0);
  EXPECT_DOUBLE_EQ(torso.upper, 0.33);
  EXPECT_DOUBLE_EQ(Pr2().torso_speed_mps(), 0.013);
  EXPECT_TRUE(torso.X_PJ.translation().isApprox(Eigen::Vector3d(-0.05, 0, 0.739675)));
  const RobotJoint& tilt = robot.joints()[static_cast<std::size_t>(Pr2().tilt_joint())];
  EXPECT_DOUBLE_EQ(tilt.lower, -0.7854);
  EXPECT_DOUBLE_EQ(tilt.upper, 1.48353);
  EXPECT_TRUE(tilt.axis_J.isApprox(Eigen::Vector3d::UnitY()));
  for (const char* joint :
       {"head_pan_joint", "head_tilt_joint", "r_shoulder_pan_joint", "l_wrist_roll_joint",
        "fl_caster_rotation_joint", "br_caster_r_wheel_joint", "r_gripper_l_finger_joint"}) {
    EXPECT_GE(robot.FindJoint(joint), 0) << joint;
  }
}

// Facts sheet §5: laser_tilt_link ground z 1.0477 (torso down) to 1.3777 (torso up), x 0.0489.
TEST(Pr2Test, LaserFrameHeightMatchesTheFactsSheet) {
  const Eigen::Isometry3d X_BL_down = Pr2().X_BL(0.0, 0.0);
  const Eigen::Isometry3d X_BL_up = Pr2().X_BL(0.33, 0.0);
  EXPECT_NEAR(X_BL_down.translation().z(), 1.0477, 1e-3);
  EXPECT_NEAR(X_BL_up.translation().z(), 1.3777, 1e-3);
  EXPECT_NEAR(X_BL_down.translation().x(), 0.0489, 1e-3);
  EXPECT_NEAR(X_BL_down.translation().y(), 0.0, 1e-12);
  // Tilting about y keeps the origin 0.03 m above the mount axis and turns the frame.
  const Eigen::Isometry3d X_BL_tilted = Pr2().X_BL(0.0, 0.5);
  EXPECT_NEAR((X_BL_tilted.translation() - X_BL_down.translation()).norm(),
              2 * 0.03 * std::sin(0.25), 1e-12);
  EXPECT_NEAR(X_BL_tilted.linear().col(0).z(), -std::sin(0.5), 1e-12);  // + tilt looks down
  // The same through the whole-robot FK.
  const auto X_WL = Pr2().robot().LinkPoses(Pr2().Configuration(0.2, 0.3));
  EXPECT_TRUE(X_WL[static_cast<std::size_t>(Pr2().laser_link())].isApprox(Pr2().X_BL(0.2, 0.3)));
  EXPECT_THROW(Pr2().X_BL(0.34, 0.0), std::invalid_argument);
  EXPECT_THROW(Pr2().X_BL(0.0, 1.5), std::invalid_argument);
}

// Facts sheet §1: base footprint 0.668 × 0.668; wheels touch the floor.
TEST(Pr2Test, TuckedRobotStaysInsideItsFootprintBelowTheHead) {
  const RobotModel& robot = Pr2().robot();
  const auto meshes = LinkCollisionMeshes(robot);
  for (double torso : {0.0, 0.33}) {
    const auto X_BL = robot.LinkPoses(Pr2().Configuration(torso, 0.0));
    Eigen::Vector3d lo = Eigen::Vector3d::Constant(1e9);
    Eigen::Vector3d hi = -lo;
    for (std::size_t l = 0; l < meshes.size(); ++l) {
      if (!meshes[l]) continue;
      for (const Eigen::Vector3d& p : meshes[l]->vertices_M) {
        lo = lo.cwiseMin(X_BL[l] * p);
        hi = hi.cwiseMax(X_BL[l] * p);
      }
    }
    EXPECT_NEAR(lo.x(), -0.338, 0.005) << torso;  // the base's rear (and its casters)
    EXPECT_LE(hi.x(), 0.34) << torso;  // tucked upper arms reach 4 mm past the base front
    EXPECT_NEAR(std::abs(lo.y()), 0.334, 0.002) << torso;
    EXPECT_NEAR(lo.z(), 0.0044, 1e-4) << torso;  // wheel bottoms, r = 0.074792
    EXPECT_NEAR(hi.z(), torso + 1.327, 0.01) << torso;
  }
}

TEST(Pr2Test, GripperGeometryPutsTheToolFrameAtXwg) {
  Eigen::Isometry3d X_WG = Eigen::Isometry3d::Identity();
  X_WG.linear() = Eigen::AngleAxisd(0.7, Eigen::Vector3d(1, 2, 3).normalized()).toRotationMatrix();
  X_WG.translation() = Eigen::Vector3d(0.3, -0.2, 0.8);
  const std::vector<BodyGeometry> bodies = Pr2().GripperGeometry(X_WG, 0.06);
  ASSERT_EQ(bodies.size(), 3U);
  EXPECT_EQ(bodies[0].name, "r_gripper_palm_link");
  for (const BodyGeometry& body : bodies) EXPECT_EQ(body.kind, BodyKind::kRobot);
  // In G: the palm lies behind the tool frame (-x), the fingers' inner faces at y = ±0.03.
  const Eigen::Isometry3d X_GW = X_WG.inverse();
  double inner_l = 1e9;
  double inner_r = -1e9;
  double palm_max_x = -1e9;
  for (const Eigen::Vector3d& p : bodies[0].mesh->vertices_M) {
    palm_max_x = std::max(palm_max_x, (X_GW * bodies[0].X_WB * p).x());
  }
  for (const Eigen::Vector3d& p : bodies[1].mesh->vertices_M) {
    inner_l = std::min(inner_l, (X_GW * bodies[1].X_WB * p).y());
  }
  for (const Eigen::Vector3d& p : bodies[2].mesh->vertices_M) {
    inner_r = std::max(inner_r, (X_GW * bodies[2].X_WB * p).y());
  }
  EXPECT_NEAR(palm_max_x, 0.125 - 0.18, 1e-12);
  EXPECT_NEAR(inner_l, 0.03, 1e-12);
  EXPECT_NEAR(inner_r, -0.03, 1e-12);
  EXPECT_THROW(Pr2().GripperGeometry(X_WG, 0.1), std::invalid_argument);
  EXPECT_NO_THROW(Pr2().GripperGeometry(X_WG, 0.09));
}

TEST(Pr2Test, RejectsAModelThatIsNoPr2) {
  const RobotModel other = RobotModel::FromString(
      R"(<robot name="x"><link name="base_footprint"/></robot>)", ".", PackagePaths());
  try {
    Pr2Model model(other);
    FAIL();
  } catch (const std::runtime_error& e) {
    EXPECT_THAT(e.what(), ::testing::HasSubstr("torso_lift_joint"));
  }
}

}  // namespace
}  // namespace vantage::sim
