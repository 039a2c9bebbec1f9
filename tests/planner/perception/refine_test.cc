// RefineHypothesis: a mug hypothesis turned 17° off the truth is brought back by ICP against
// the target points of two views (the second sees the handle); a bound on the move refuses a
// jump; bad input is refused with a reason, never refined.
#include "planner/perception/refine.h"

#include <gtest/gtest.h>

#include <numbers>

#include "planner/core/pose.h"
#include "tests/planner/perception/synthetic.h"

namespace vantage::planner {
namespace {

using testing::MakeCup;
using testing::MakeScan;
using testing::PartialView;

constexpr double kDeg = std::numbers::pi / 180.0;

struct Fixture {
  std::vector<ObjectClass> classes{MakeCup("mug", 0.04, 0.1, true)};
  PerceptionParams params;
  PreparedDatabase prepared = PrepareDatabase(classes, params);
  PlanarPose truth{0.05, -0.02, 0.7};
  Observation observation;

  Fixture() {
    const Eigen::Isometry3d X_WO = ToIsometry(truth, 0.7);
    // Two views: from the handle's far side, then from where the handle shows.
    const Eigen::Vector3d s1(-0.9, -0.6, 1.5), s2(0.9, 0.9, 1.4);
    std::vector<Eigen::Vector3d> all;
    for (const Eigen::Vector3d& s : {s1, s2}) {
      const auto pts = PartialView(classes[0], X_WO, s, 0.0007, 7);
      all.insert(all.end(), pts.begin(), pts.end());
    }
    const auto first = PartialView(classes[0], X_WO, s1, 0.0007, 7);
    Eigen::Vector3d hint = Eigen::Vector3d::Zero();
    for (const auto& p : first) hint += p;
    hint /= static_cast<double>(first.size());
    const Segmentation seg = Segment(MakeScan(first, s1), hint, params);
    EXPECT_EQ(seg.status, PerceptionStatus::kOk) << seg.message;
    observation = seg.observation;
    observation.target_W = all;
  }
};

TEST(RefineHypothesis, BringsATurnedHypothesisBackToTheTruth) {
  const Fixture f;
  const Hypothesis off = testing::HypothesisAt(
      f.classes[0], PlanarPose{f.truth.x_m + 0.004, f.truth.y_m, f.truth.yaw_rad + 17 * kDeg}, 0.7);
  const RefinedHypothesis r =
      RefineHypothesis(off, f.observation, f.classes, f.prepared, f.params, 0.03, 0.5);
  ASSERT_TRUE(r.refined) << r.reason;
  EXPECT_LT(r.fitness_after_m, r.fitness_before_m);
  const PlanarPose got = ToPlanarPose(r.hypothesis.X_WO);
  EXPECT_LT(std::abs(WrapAngle(got.yaw_rad - f.truth.yaw_rad)), 3 * kDeg);
  EXPECT_LT(std::hypot(got.x_m - f.truth.x_m, got.y_m - f.truth.y_m), 0.003);
  EXPECT_NEAR(r.turned_rad, 17 * kDeg, 4 * kDeg);
  // The hypothesis' clouds and grasps move with it.
  ASSERT_EQ(r.hypothesis.cloud_W.size(), f.classes[0].cloud.p_O.size());
  EXPECT_LT((r.hypothesis.cloud_W[0] - r.hypothesis.X_WO * f.classes[0].cloud.p_O[0]).norm(),
            1e-12);
  ASSERT_EQ(r.hypothesis.X_WG.size(), f.classes[0].grasps.size());
}

TEST(RefineHypothesis, ABoundOnTheMoveRefusesIt) {
  const Fixture f;
  // 6 mm off: ICP moves it back by about that much, more than the 1 mm allowed.
  const Hypothesis off = testing::HypothesisAt(
      f.classes[0], PlanarPose{f.truth.x_m + 0.006, f.truth.y_m, f.truth.yaw_rad}, 0.7);
  const RefinedHypothesis r =
      RefineHypothesis(off, f.observation, f.classes, f.prepared, f.params, 0.001, 0.5);
  EXPECT_FALSE(r.refined);
  EXPECT_NE(r.reason.find("too far"), std::string::npos) << r.reason;
  EXPECT_TRUE(r.hypothesis.X_WO.isApprox(off.X_WO));
  EXPECT_EQ(r.fitness_after_m, r.fitness_before_m);
}

TEST(RefineHypothesis, BadInputIsRefusedWithAReason) {
  const Fixture f;
  Hypothesis h = testing::HypothesisAt(f.classes[0],
                                       PlanarPose{f.truth.x_m, f.truth.y_m, f.truth.yaw_rad}, 0.7);
  h.class_index = 3;
  EXPECT_FALSE(RefineHypothesis(h, f.observation, f.classes, f.prepared, f.params, 1, 1).refined);
  h.class_index = 0;
  h.stable_pose_index = 5;
  const RefinedHypothesis no_pose =
      RefineHypothesis(h, f.observation, f.classes, f.prepared, f.params, 1, 1);
  EXPECT_FALSE(no_pose.refined);
  EXPECT_NE(no_pose.reason.find("stable pose"), std::string::npos);
  h.stable_pose_index = 0;
  Observation empty = f.observation;
  empty.target_W.clear();
  EXPECT_FALSE(RefineHypothesis(h, empty, f.classes, f.prepared, f.params, 1, 1).refined);
}

}  // namespace
}  // namespace vantage::planner
