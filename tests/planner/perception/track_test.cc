// TrackHypotheses: a fragment that later becomes the whole object. The first view shows only
// the half of a mug's body on one side of a plane (a neighbour hides the rest); a hypothesis
// registered from it sits off the truth. Once a second view shows the rest, ICP against the
// accumulated points brings it onto the truth, within the bounds from where it was born, and
// its template, grasps and symmetry sector move with it. Bounds and poses ICP cannot hold
// leave a hypothesis where it is.
#include "planner/perception/track.h"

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
  Observation fragment, whole;

  Fixture() {
    const Eigen::Isometry3d X_WO = ToIsometry(truth, 0.7);
    const Eigen::Vector3d s1(-0.9, -0.6, 1.5), s2(0.9, 0.9, 1.4);
    // The first view: only the part of the mug on the −y side of its axis.
    const auto first =
        PartialView(classes[0], X_WO, s1, 0.0007, 7, X_WO.translation(), Eigen::Vector3d::UnitY());
    const auto second = PartialView(classes[0], X_WO, s2, 0.0007, 8);
    Eigen::Vector3d hint = Eigen::Vector3d::Zero();
    for (const auto& p : first) hint += p;
    hint /= static_cast<double>(first.size());
    const Segmentation seg = Segment(MakeScan(first, s1), hint, params);
    EXPECT_EQ(seg.status, PerceptionStatus::kOk) << seg.message;
    fragment = seg.observation;
    fragment.target_W = first;
    whole = fragment;
    whole.target_W.insert(whole.target_W.end(), second.begin(), second.end());
  }
};

TEST(TrackHypotheses, AFragmentThatBecomesTheWholeObjectPullsTheHypothesisOntoIt) {
  const Fixture f;
  // Born 8 mm and 6° off, as a registration of the half-body fragment may leave it.
  const PlanarPose born{f.truth.x_m + 0.008, f.truth.y_m, f.truth.yaw_rad + 6 * kDeg};
  const std::vector<Hypothesis> belief = {testing::HypothesisAt(f.classes[0], born, 0.7)};
  const std::vector<Eigen::Isometry3d> born_W = {belief[0].X_WO};
  const std::vector<TrackedPose> t =
      TrackHypotheses(belief, {0}, born_W, f.whole, f.classes, f.prepared, f.params, 0.03, 0.35);
  ASSERT_EQ(t.size(), 1u);
  ASSERT_TRUE(t[0].moved);
  EXPECT_LT(t[0].fitness_after_m, t[0].fitness_before_m);
  const PlanarPose got = ToPlanarPose(t[0].X_WO);
  EXPECT_LT(std::hypot(got.x_m - f.truth.x_m, got.y_m - f.truth.y_m), 0.003);
  EXPECT_LT(std::abs(WrapAngle(got.yaw_rad - f.truth.yaw_rad)), 3 * kDeg);
  EXPECT_NEAR(t[0].moved_m, 0.008, 0.004);
  // The hypothesis moves rigidly: template, normals, grasps and the sector's point.
  Hypothesis moved = belief[0];
  MoveHypothesis(moved, t[0].X_WO);
  EXPECT_TRUE(moved.X_WO.isApprox(t[0].X_WO));
  for (size_t i = 0; i < moved.cloud_W.size(); i += 97) {
    EXPECT_LT((moved.cloud_W[i] - t[0].X_WO * f.classes[0].cloud.p_O[i]).norm(), 1e-9);
    EXPECT_LT((moved.normals_W[i] - t[0].X_WO.linear() * f.classes[0].cloud.n_O[i]).norm(), 1e-9);
  }
  for (size_t g = 0; g < moved.X_WG.size(); ++g) {
    EXPECT_TRUE(moved.X_WG[g].isApprox(t[0].X_WO * f.classes[0].grasps[g].X_OG));
  }
  EXPECT_LT((moved.sector_point_W - t[0].X_WO.translation()).norm(), 1e-9);
}

TEST(TrackHypotheses, BoundsFromBirthAndNonPlanarCopiesHoldAHypothesisWhereItIs) {
  const Fixture f;
  const PlanarPose born{f.truth.x_m + 0.008, f.truth.y_m, f.truth.yaw_rad};
  std::vector<Hypothesis> belief = {testing::HypothesisAt(f.classes[0], born, 0.7)};
  // Bounded at 2 mm from birth: the 8 mm the truth needs is refused.
  const std::vector<TrackedPose> bounded = TrackHypotheses(
      belief, {0}, {belief[0].X_WO}, f.whole, f.classes, f.prepared, f.params, 0.002, 0.35);
  EXPECT_FALSE(bounded[0].moved);
  // Born where the truth is, already refined 8 mm away: the bound is from birth, not from now.
  const std::vector<TrackedPose> from_birth =
      TrackHypotheses(belief, {0}, {ToIsometry(f.truth, 0.7)}, f.whole, f.classes, f.prepared,
                      f.params, 0.003, 0.35);
  EXPECT_TRUE(from_birth[0].moved);
  // A copy turned about a horizontal axis is no planar pose of the stable pose: left alone.
  Hypothesis tilted = belief[0];
  Eigen::Isometry3d X = tilted.X_WO;
  X.linear() = X.linear() * Eigen::AngleAxisd(0.5, Eigen::Vector3d::UnitX()).toRotationMatrix();
  MoveHypothesis(tilted, X);
  const std::vector<TrackedPose> t = TrackHypotheses({tilted}, {0}, {tilted.X_WO}, f.whole,
                                                     f.classes, f.prepared, f.params, 0.03, 0.35);
  EXPECT_FALSE(t[0].moved);
  // Too few target points: nothing moves.
  Observation empty = f.whole;
  empty.target_W.resize(2);
  EXPECT_FALSE(TrackHypotheses(belief, {0}, {belief[0].X_WO}, empty, f.classes, f.prepared,
                               f.params, 0.03, 0.35)[0]
                   .moved);
}

}  // namespace
}  // namespace vantage::planner
