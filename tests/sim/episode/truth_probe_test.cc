// The truth probe on hand-made scenes: the true mug weighed against a rendering of itself, a
// veto the probe must report, the belief search (generated, rank, nearest), the stable pose of
// the truth, and the campaign aggregate of the per-episode totals.

#include "sim/episode/truth_probe.h"

#include <gtest/gtest.h>

#include "sim/campaign/truth_probe_summary.h"
#include "tests/planner/decision/decision_fixtures.h"

namespace vantage::sim {
namespace {

using planner::testing::CupAndMugClasses;
using planner::testing::kPi;
using planner::testing::kTableZ;
using planner::testing::MakeHypothesis;
using planner::testing::MugTemplate;
using planner::testing::MugWorld;
using planner::testing::PoseOnTable;
using planner::testing::Render;

// The fixture's mug as a database class: its template, one upright stable pose and one lying.
planner::ObjectClass MugClass() {
  planner::ObjectClass mug = CupAndMugClasses()[1];
  const auto t = MugTemplate();
  mug.cloud.p_O = t.p_O;
  mug.cloud.n_O = t.n_O;
  mug.cloud.label.assign(t.p_O.size(), 1);
  planner::SymmetryDef none;
  none.label = 1;
  mug.symmetries = {none};
  planner::StablePose upright;
  upright.probability = 0.6;
  planner::StablePose lying;
  lying.R_PO = Eigen::AngleAxisd(0.5 * kPi, Eigen::Vector3d::UnitX()).toRotationMatrix();
  lying.probability = 0.4;
  mug.stable_poses = {upright, lying};
  return mug;
}

const Eigen::Vector3d kSensor(-0.8, 0.3, 1.3);

TEST(TruthProbe, TheTrueMugFitsItsOwnRenderingAndIsInTheBelief) {
  const planner::ObjectClass mug = MugClass();
  const Eigen::Isometry3d X_WO = PoseOnTable(0.02, -0.01, 0.6);
  const planner::Hypothesis truth = TruthHypothesis(mug, 1, X_WO);
  EXPECT_EQ(truth.stable_pose_index, 0);
  EXPECT_EQ(truth.cloud_W.size(), mug.cloud.p_O.size());
  const planner::Observation o =
      Render(MugWorld(X_WO, true, {}), kSensor, X_WO.translation(), 0.004, 0.2, 0.0);
  ASSERT_GT(o.target_W.size(), 50u);
  // The belief: the right mug pose (5 mm off) second by p, a mug turned 90° first.
  std::vector<planner::Hypothesis> belief;
  belief.push_back(
      MakeHypothesis("mug", 1, MugTemplate(), PoseOnTable(0.02, -0.01, 0.6 + kPi / 2), 0, 0.5));
  belief.push_back(MakeHypothesis("mug", 1, MugTemplate(), PoseOnTable(0.025, -0.01, 0.6), 1, 0.3));
  const TruthProbeStep s = ProbeTruth(truth, mug, o, belief, planner::BeliefParams{});
  ASSERT_TRUE(s.weighed);
  EXPECT_GT(s.weight.fitness_weight, 0.9);
  EXPECT_EQ(s.weight.PenaltyReasons(), "");
  EXPECT_TRUE(s.generated);
  EXPECT_EQ(s.rank, 2);
  EXPECT_NEAR(s.p_normalised, 0.3 / 0.8, 1e-12);
  EXPECT_EQ(s.nearest_index, 1);
  EXPECT_NEAR(s.nearest_position_m, 0.005, 1e-9);
  EXPECT_NEAR(s.nearest_rotation_rad, 0.0, 1e-9);

  // The right pose at p = 0: generated, but not in the living belief.
  belief[1].p = 0.0;
  const TruthProbeStep dead = ProbeTruthWithoutUpdate(truth, mug, belief);
  EXPECT_FALSE(dead.weighed);
  EXPECT_TRUE(dead.generated);
  EXPECT_EQ(dead.rank, 0);
  // Only the turned one: not generated; the nearest is it, 90° off.
  belief.pop_back();
  const TruthProbeStep far = ProbeTruthWithoutUpdate(truth, mug, belief);
  EXPECT_FALSE(far.generated);
  EXPECT_EQ(far.nearest_index, 0);
  EXPECT_NEAR(far.nearest_rotation_rad, kPi / 2, 1e-9);
}

TEST(TruthProbe, ReportsThePriorThatVetoesTheTruth) {
  const planner::ObjectClass mug = MugClass();
  const Eigen::Isometry3d X_WO = PoseOnTable(0.0, 0.0, 0.0);
  const planner::Hypothesis truth = TruthHypothesis(mug, 1, X_WO);
  planner::Observation o =
      Render(MugWorld(X_WO, true, {}), kSensor, X_WO.translation(), 0.004, 0.2, 0.0);
  // Obstacle points deep inside the body: the collision prior must fire on the truth.
  for (int k = 0; k < 8; ++k) o.obstacle_W.emplace_back(0.0, 0.003 * k, kTableZ + 0.05);
  const TruthProbeStep s = ProbeTruth(truth, mug, o, {}, planner::BeliefParams{});
  EXPECT_TRUE(s.weight.collision);
  EXPECT_EQ(s.weight.collision_points, 8);
  EXPECT_FALSE(s.generated);
  EXPECT_EQ(s.nearest_index, -1);
  const auto j = TruthProbeJson(s);
  EXPECT_EQ(j["priors"]["collision"]["vetoed"], true);
  EXPECT_EQ(j["priors"]["collision"]["points"], 8);
  EXPECT_EQ(j["priors"]["free_space"]["vetoed"], false);
  EXPECT_TRUE(j["nearest"].is_null());
}

TEST(TruthProbe, NearestStablePoseFollowsTheTiltNotTheYaw) {
  const planner::ObjectClass mug = MugClass();
  Eigen::Isometry3d lying = Eigen::Isometry3d::Identity();
  lying.linear() = (Eigen::AngleAxisd(1.1, Eigen::Vector3d::UnitZ()) *
                    Eigen::AngleAxisd(0.5 * kPi + 0.05, Eigen::Vector3d::UnitX()))
                       .toRotationMatrix();
  EXPECT_EQ(NearestStablePose(mug, lying), 1);
  EXPECT_EQ(NearestStablePose(mug, PoseOnTable(0, 0, 2.0)), 0);
}

TEST(TruthProbeSummary, EpisodeTotalsAggregatePerPriorAndRoundTrip) {
  std::vector<TruthProbeStep> steps(3);
  for (auto& s : steps) s.weighed = true;
  steps[0].weight.fitness_weight = 0.95;
  steps[1].weight.fitness_weight = 0.5;
  steps[1].weight.free_space = true;
  steps[2].weight.fitness_weight = 0.99;
  steps[2].weight.free_space = true;
  steps[2].weight.shape = true;
  steps[2].rank = 3;
  steps[1].generated = true;
  const auto episode = TruthProbeSummaryJson(steps);
  EXPECT_EQ(episode["views"], 3);
  EXPECT_EQ(episode["vetoes"]["free_space"], 2);
  EXPECT_EQ(episode["vetoes"]["any"], 2);
  EXPECT_DOUBLE_EQ(episode["median_fitness_weight"].get<double>(), 0.95);
  const auto a = TruthProbeTotals::FromJson(episode);
  ASSERT_TRUE(a.has_value());
  EXPECT_EQ(a->final_rank, 3);
  EXPECT_TRUE(a->generated);
  const auto round = TruthProbeTotals::FromJson(nlohmann::json::parse(a->ToJson().dump()));
  ASSERT_TRUE(round.has_value());
  EXPECT_TRUE(*round == *a);
  TruthProbeTotals b;  // an episode of one clean view, truth never generated
  b.views = 1;
  b.fitness_weights = {0.2};
  const auto agg = TruthProbeAggregate({&*a, &b});
  EXPECT_EQ(agg["views"], 4);
  EXPECT_EQ(agg["priors"]["free_space"]["views_vetoed"], 2);
  EXPECT_DOUBLE_EQ(agg["priors"]["free_space"]["view_rate"].get<double>(), 0.5);
  EXPECT_DOUBLE_EQ(agg["priors"]["free_space"]["episode_rate"].get<double>(), 0.5);
  EXPECT_DOUBLE_EQ(agg["priors"]["collision"]["view_rate"].get<double>(), 0.0);
  EXPECT_DOUBLE_EQ(agg["priors"]["shape"]["views_vetoed"].get<int>(), 1);
  EXPECT_DOUBLE_EQ(agg["fitness_weight"]["median"].get<double>(), 0.5 * (0.5 + 0.95));
  EXPECT_DOUBLE_EQ(agg["fitness_weight"]["share_at_least_0_9"].get<double>(), 0.5);
  EXPECT_DOUBLE_EQ(agg["generated_rate"].get<double>(), 0.5);
  EXPECT_DOUBLE_EQ(agg["in_belief_at_end_rate"].get<double>(), 0.5);
  EXPECT_DOUBLE_EQ(agg["most_probable_at_end_rate"].get<double>(), 0.0);
  EXPECT_TRUE(TruthProbeAggregate({}).is_null());
}

}  // namespace
}  // namespace vantage::sim
