#include <gtest/gtest.h>

#include <cmath>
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

Eigen::Isometry3d PoseAt(double x, double y, double yaw) {
  Eigen::Isometry3d X = Eigen::Isometry3d::Identity();
  X.linear() = Yaw(yaw);
  X.translation() = Eigen::Vector3d(x, y, 0.75);
  return X;
}

planner::Hypothesis Hyp(const std::string& class_name, const Eigen::Isometry3d& X_WO, double p) {
  planner::Hypothesis h;
  h.class_name = class_name;
  h.X_WO = X_WO;
  h.p = p;
  return h;
}

// The estimate at stop: the grasped pose when the planner grasped, else its most probable
// hypothesis, else none.
TEST(EstimateAtStop, GraspedPoseElseMostProbableHypothesis) {
  const std::vector<planner::Hypothesis> belief = {Hyp("mug", PoseAt(0.1, 0, 0), 0.2),
                                                   Hyp("cup", PoseAt(0.0, 0, 0), 0.5),
                                                   Hyp("bowl", PoseAt(0.0, 0.1, 0), 0.3)};
  planner::Decision give_up;
  give_up.kind = planner::DecisionKind::kGiveUp;
  const auto from_belief = EstimateAtStop(give_up, belief);
  ASSERT_TRUE(from_belief);
  EXPECT_EQ(from_belief->source, "belief");
  EXPECT_EQ(from_belief->class_name, "cup");
  planner::Decision grasp;
  grasp.kind = planner::DecisionKind::kGrasp;
  grasp.class_name = "mug";
  grasp.X_WO = PoseAt(0.3, 0.0, 1.0);
  const auto grasped = EstimateAtStop(grasp, belief);
  ASSERT_TRUE(grasped);
  EXPECT_EQ(grasped->source, "grasp");
  EXPECT_EQ(grasped->class_name, "mug");
  EXPECT_TRUE(grasped->X_WO.isApprox(grasp.X_WO));
  std::vector<planner::Hypothesis> vetoed = belief;
  for (planner::Hypothesis& h : vetoed) h.p = 0.0;
  EXPECT_FALSE(EstimateAtStop(give_up, vetoed));
  EXPECT_FALSE(EstimateAtStop(give_up, {}));
}

// Recognized: the right class within 2 cm and 15° modulo the class's symmetry.
TEST(ScoreRecognition, ClassAndPoseModuloSymmetryWithinTheScoringTolerances) {
  const auto revolution = Def(1, planner::SymmetryType::kRevolution);
  const auto none = Def(0, planner::SymmetryType::kNone);
  planner::ObjectClass cup = ClassWithLabels({revolution}, {1, 1});
  cup.name = "cup";
  planner::ObjectClass mug = ClassWithLabels({none, revolution}, {1, 0});
  mug.name = "mug";
  const Eigen::Isometry3d truth = PoseAt(0.1, 0.2, 0.5);
  auto estimate = [](const std::string& c, const Eigen::Isometry3d& X) {
    return std::optional<PoseEstimate>(PoseEstimate{"belief", c, X});
  };
  // A cup turned by any yaw is the same cup.
  Recognition r = ScoreRecognition(cup, truth, estimate("cup", PoseAt(0.11, 0.21, 2.5)));
  EXPECT_TRUE(r.recognized);
  EXPECT_EQ(r.source, "belief");
  EXPECT_NEAR(r.translation_error_m, std::sqrt(2.0) * 0.01, 1e-12);
  EXPECT_NEAR(r.rotation_error_rad, 0.0, 1e-12);
  // 2.5 cm off: not recognized.
  EXPECT_FALSE(ScoreRecognition(cup, truth, estimate("cup", PoseAt(0.125, 0.2, 0.5))).recognized);
  // A mug's handle makes yaw count: 14° passes, 16° does not.
  const double deg = std::numbers::pi / 180.0;
  EXPECT_TRUE(
      ScoreRecognition(mug, truth, estimate("mug", PoseAt(0.1, 0.2, 0.5 + 14 * deg))).recognized);
  r = ScoreRecognition(mug, truth, estimate("mug", PoseAt(0.1, 0.2, 0.5 + 16 * deg)));
  EXPECT_FALSE(r.recognized);
  EXPECT_TRUE(r.class_right);
  EXPECT_NEAR(r.rotation_error_rad, 16 * deg, 1e-9);
  // The wrong class at the true pose, and no estimate at all.
  r = ScoreRecognition(mug, truth, estimate("cup", truth));
  EXPECT_FALSE(r.recognized);
  EXPECT_FALSE(r.class_right);
  EXPECT_EQ(r.class_name, "cup");
  EXPECT_TRUE(std::isnan(r.translation_error_m));
  r = ScoreRecognition(mug, truth, std::nullopt);
  EXPECT_FALSE(r.recognized);
  EXPECT_EQ(r.source, "none");
}

}  // namespace
}  // namespace vantage::sim
