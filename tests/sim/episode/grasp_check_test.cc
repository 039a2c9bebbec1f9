#include "sim/episode/grasp_check.h"

#include <gtest/gtest.h>

#include <memory>

#include "sim/core/triangle_mesh.h"

namespace vantage::sim {
namespace {

// A 1 m table top (top face at z = 0.75) and a 5 × 5 × 10 cm box standing on it at the origin.
WorldGeometry TableAndBox() {
  WorldGeometry geometry;
  BodyGeometry table;
  table.body_id = 0;
  table.kind = BodyKind::kTable;
  table.name = "table";
  table.mesh = std::make_shared<const TriangleMesh>(MakeBoxMesh({1.0, 1.0, 0.04}));
  table.X_WB.translation() = Eigen::Vector3d(0, 0, 0.73);
  geometry.bodies.push_back(table);
  BodyGeometry box;
  box.body_id = 1;
  box.kind = BodyKind::kObject;
  box.name = "target_box";
  box.class_name = "test_box";
  box.mesh = std::make_shared<const TriangleMesh>(MakeBoxMesh({0.05, 0.05, 0.10}));
  box.X_WB.translation() = Eigen::Vector3d(0, 0, 0.80);
  geometry.bodies.push_back(box);
  return geometry;
}

const Pr2Model& Pr2() {
  static const Pr2Model pr2 = Pr2Model::LoadDefault();
  return pr2;
}

// Side grasp: approach along +x, fingers closing along y, tool frame at the box centre.
Eigen::Isometry3d SideGrasp(double z_m) {
  Eigen::Isometry3d X_WG = Eigen::Isometry3d::Identity();
  X_WG.translation() = Eigen::Vector3d(0, 0, z_m);
  return X_WG;
}

TEST(GraspChecker, OpenGripperAroundTheBoxClosesOnIt) {
  const GraspChecker checker(TableAndBox(), Pr2());
  const GraspCheck check = checker.Check(SideGrasp(0.80), 0.08, "target_box");
  EXPECT_TRUE(check.feasible) << check.reason;
  EXPECT_TRUE(check.collisions.empty());
  EXPECT_TRUE(check.left_finger_contact);
  EXPECT_TRUE(check.right_finger_contact);
  // The fingers meet the 5 cm box at a gap of about 5 cm (2 mm closing steps).
  EXPECT_NEAR(check.contact_opening_m, 0.05, 0.003);
}

TEST(GraspChecker, GripperThroughTheTableIsInfeasible) {
  const GraspChecker checker(TableAndBox(), Pr2());
  const GraspCheck check = checker.Check(SideGrasp(0.755), 0.08, "target_box");
  EXPECT_FALSE(check.feasible);
  ASSERT_FALSE(check.collisions.empty());
  EXPECT_EQ(check.collisions.front(), "table");
}

TEST(GraspChecker, TooNarrowAnOpeningCutsTheTarget) {
  const GraspChecker checker(TableAndBox(), Pr2());
  const GraspCheck check = checker.Check(SideGrasp(0.80), 0.03, "target_box");
  EXPECT_FALSE(check.feasible);
  EXPECT_NE(check.reason.find("target_box"), std::string::npos) << check.reason;
}

TEST(GraspChecker, GripperBesideTheBoxClosesOnNothing) {
  const GraspChecker checker(TableAndBox(), Pr2());
  Eigen::Isometry3d X_WG = SideGrasp(0.80);
  X_WG.translation().y() = 0.2;
  const GraspCheck check = checker.Check(X_WG, 0.08, "target_box");
  EXPECT_FALSE(check.feasible);
  EXPECT_NE(check.reason.find("either finger"), std::string::npos) << check.reason;
}

TEST(GraspChecker, UnknownTargetIsAnError) {
  const GraspChecker checker(TableAndBox(), Pr2());
  EXPECT_THROW(checker.Check(SideGrasp(0.8), 0.08, "nope"), std::invalid_argument);
}

}  // namespace
}  // namespace vantage::sim
