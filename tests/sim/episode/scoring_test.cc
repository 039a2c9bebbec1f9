#include <gtest/gtest.h>

#include <numbers>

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

Eigen::Matrix3d Yaw(double a) {
  return Eigen::AngleAxisd(a, Eigen::Vector3d::UnitZ()).toRotationMatrix();
}

TEST(RotationErrorModuloSymmetry, BodyOfRevolutionIgnoresYawButNotTilt) {
  planner::SymmetryDef revolution;
  revolution.label = 1;
  revolution.type = planner::SymmetryType::kRevolution;
  const auto bowl = ClassWithLabels({revolution}, {1, 1, 1});
  EXPECT_NEAR(RotationErrorModuloSymmetry(bowl, Yaw(0.3), Yaw(2.5)), 0.0, 1e-12);
  const Eigen::Matrix3d tilted = Yaw(0.3) * Eigen::AngleAxisd(0.2, Eigen::Vector3d::UnitX());
  EXPECT_NEAR(RotationErrorModuloSymmetry(bowl, Yaw(0.3), tilted), 0.2, 1e-12);
}

TEST(RotationErrorModuloSymmetry, AHandleMakesYawCount) {
  planner::SymmetryDef revolution, none;
  revolution.label = 1;
  revolution.type = planner::SymmetryType::kRevolution;
  none.label = 0;
  none.type = planner::SymmetryType::kNone;
  const auto mug = ClassWithLabels({none, revolution}, {1, 1, 0});
  EXPECT_NEAR(RotationErrorModuloSymmetry(mug, Yaw(0.3), Yaw(0.5)), 0.2, 1e-12);
  EXPECT_NEAR(RotationErrorModuloSymmetry(mug, Yaw(3.0), Yaw(-3.0)), 2.0 * std::numbers::pi - 6.0,
              1e-12);
}

TEST(RotationErrorModuloSymmetry, NFoldTakesTheNearestSymmetricPose) {
  planner::SymmetryDef two_fold;
  two_fold.label = 2;
  two_fold.type = planner::SymmetryType::kNFold;
  two_fold.order = 2;
  const auto pot = ClassWithLabels({two_fold}, {2, 2});
  EXPECT_NEAR(RotationErrorModuloSymmetry(pot, Yaw(0.0), Yaw(std::numbers::pi + 0.1)), 0.1, 1e-12);
}

}  // namespace
}  // namespace vantage::sim
