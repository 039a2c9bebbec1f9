#include <gtest/gtest.h>

#include <numbers>

#include "planner/objects/pose_distance.h"
#include "sim/episode/episode.h"

namespace vantage::sim {
namespace {

planner::ObjectClass ClassWithLabels(std::vector<planner::SymmetryDef> defs,
                                     std::vector<int> labels) {
  planner::ObjectClass c;
  c.name = "test";
  c.symmetries = std::move(defs);
  c.cloud.label = std::move(labels);
  c.cloud.p_O.resize(c.cloud.label.size(), Eigen::Vector3d::Zero());
  c.cloud.n_O.resize(c.cloud.label.size(), Eigen::Vector3d::UnitZ());
  return c;
}

planner::SymmetryDef Def(int label, planner::SymmetryType type, int order = 0) {
  planner::SymmetryDef d;
  d.label = label;
  d.type = type;
  d.order = order;
  return d;
}

Eigen::Matrix3d Yaw(double a) {
  return Eigen::AngleAxisd(a, Eigen::Vector3d::UnitZ()).toRotationMatrix();
}

TEST(RotationErrorModuloSymmetry, BodyOfRevolutionIgnoresYawButNotTilt) {
  const auto revolution = Def(1, planner::SymmetryType::kRevolution);
  const auto bowl = ClassWithLabels({revolution}, {1, 1, 1});
  EXPECT_NEAR(RotationErrorModuloSymmetry(bowl, Yaw(0.3), Yaw(2.5)), 0.0, 1e-12);
  const Eigen::Matrix3d tilted = Yaw(0.3) * Eigen::AngleAxisd(0.2, Eigen::Vector3d::UnitX());
  EXPECT_NEAR(RotationErrorModuloSymmetry(bowl, Yaw(0.3), tilted), 0.2, 1e-12);
}

TEST(RotationErrorModuloSymmetry, AHandleMakesYawCount) {
  const auto revolution = Def(1, planner::SymmetryType::kRevolution);
  const auto none = Def(0, planner::SymmetryType::kNone);
  const auto mug = ClassWithLabels({none, revolution}, {1, 1, 0});
  EXPECT_NEAR(RotationErrorModuloSymmetry(mug, Yaw(0.3), Yaw(0.5)), 0.2, 1e-12);
  EXPECT_NEAR(RotationErrorModuloSymmetry(mug, Yaw(3.0), Yaw(-3.0)), 2.0 * std::numbers::pi - 6.0,
              1e-12);
}

TEST(RotationErrorModuloSymmetry, NFoldTakesTheNearestSymmetricPose) {
  const auto two_fold = Def(2, planner::SymmetryType::kNFold, 2);
  const auto pot = ClassWithLabels({two_fold}, {2, 2});
  EXPECT_NEAR(RotationErrorModuloSymmetry(pot, Yaw(0.0), Yaw(std::numbers::pi + 0.1)), 0.1, 1e-12);
}

// A body of revolution with two opposite handles (the cooking pot) looks the same turned by
// 180°: the revolution label allows every turn, so the handles' 2-fold symmetry is the shape's.
TEST(RotationErrorModuloSymmetry, RevolutionBodyWithNFoldHandlesTakesTheirSymmetry) {
  const auto revolution = Def(0, planner::SymmetryType::kRevolution);
  const auto two_fold = Def(1, planner::SymmetryType::kNFold, 2);
  const auto four_fold = Def(2, planner::SymmetryType::kNFold, 4);
  const auto six_fold = Def(3, planner::SymmetryType::kNFold, 6);
  const auto none = Def(4, planner::SymmetryType::kNone);
  const double pi = std::numbers::pi;
  const auto pot = ClassWithLabels({revolution, two_fold}, {0, 0, 0, 1, 1});
  EXPECT_NEAR(RotationErrorModuloSymmetry(pot, Yaw(0.3), Yaw(0.3 + pi)), 0.0, 1e-12);
  EXPECT_NEAR(RotationErrorModuloSymmetry(pot, Yaw(0.3), Yaw(0.3 + pi - 0.1)), 0.1, 1e-12);
  EXPECT_NEAR(RotationErrorModuloSymmetry(pot, Yaw(0.0), Yaw(pi / 2)), pi / 2, 1e-12);
  // Tilt still counts.
  const Eigen::Matrix3d tilted = Yaw(pi) * Eigen::AngleAxisd(0.2, Eigen::Vector3d::UnitX());
  EXPECT_NEAR(RotationErrorModuloSymmetry(pot, Yaw(0.0), tilted), 0.2, 1e-12);
  // 4-fold and 6-fold parts share only the 2-fold turns.
  const auto mixed = ClassWithLabels({revolution, four_fold, six_fold}, {0, 2, 3});
  EXPECT_NEAR(RotationErrorModuloSymmetry(mixed, Yaw(0.0), Yaw(pi)), 0.0, 1e-12);
  EXPECT_NEAR(RotationErrorModuloSymmetry(mixed, Yaw(0.0), Yaw(pi / 2)), pi / 2, 1e-12);
  // A part without symmetry pins the pose down, whatever else the shape has.
  const auto pinned = ClassWithLabels({revolution, two_fold, none}, {0, 1, 4});
  EXPECT_NEAR(RotationErrorModuloSymmetry(pinned, Yaw(0.0), Yaw(pi)), pi, 1e-12);
}

// Symmetry about another line does not count as symmetry about O's z axis.
TEST(TurnSymmetryOrder, OnlyPartsAboutTheSameLineCount) {
  const auto revolution = Def(0, planner::SymmetryType::kRevolution);
  const auto two_fold = Def(1, planner::SymmetryType::kNFold, 2);
  const Eigen::Vector3d z = Eigen::Vector3d::UnitZ(), o = Eigen::Vector3d::Zero();
  EXPECT_EQ(planner::TurnSymmetryOrder(ClassWithLabels({revolution}, {0, 0}), z, o), 0);
  EXPECT_EQ(planner::TurnSymmetryOrder(ClassWithLabels({revolution, two_fold}, {0, 1}), z, o), 2);
  // The same axis given reversed, and through another point of the line.
  EXPECT_EQ(planner::TurnSymmetryOrder(ClassWithLabels({revolution, two_fold}, {0, 1}), -z,
                                       Eigen::Vector3d(0, 0, 0.05)),
            2);
  // The handles' symmetry about a parallel line 1 cm away, or about x: none about z.
  planner::SymmetryDef shifted = two_fold;
  shifted.point_O = Eigen::Vector3d(0.01, 0, 0);
  EXPECT_EQ(planner::TurnSymmetryOrder(ClassWithLabels({revolution, shifted}, {0, 1}), z, o), 1);
  planner::SymmetryDef about_x = revolution;
  about_x.axis_O = Eigen::Vector3d::UnitX();
  EXPECT_EQ(planner::TurnSymmetryOrder(ClassWithLabels({about_x}, {0}), z, o), 1);
  EXPECT_EQ(planner::TurnSymmetryOrder(ClassWithLabels({}, {}), z, o), 1);
}

}  // namespace
}  // namespace vantage::sim
