#include "planner/decision/recognizer.h"

#include <gtest/gtest.h>

#include <cmath>
#include <optional>
#include <stdexcept>

#include "planner/core/pose.h"
#include "planner/decision/actions.h"
#include "planner/decision/perception_functions.h"
#include "tests/planner/decision/decision_fixtures.h"

namespace vantage::planner {
namespace {

using testing::kPi;

const ViewPose kStart{kPi, 0.0};

// The constructed scene: the true object is a mug at the table centre whose handle points away
// from the start view (+x, the robot starts at −x), a box obstacle on its +y side, and a belief
// of one cup and eight mug yaws. The fake perception renders the scene from the scan's view.
struct Scene {
  std::vector<ObjectClass> classes = testing::CupAndMugClasses();
  std::vector<ObstaclePrimitive> obstacles = {
      testing::BoxPrimitive({-0.02, 0.14, 0.8}, 0.2, {0.03, 0.03, 0.05})};
  testing::World world;
  std::vector<Hypothesis> hypotheses = testing::CupVsMugBelief();
  SensorRigParams rig;
  int segment_calls = 0;
  int hypothesize_calls = 0;

  explicit Scene(double true_yaw = 0.0, bool handle = true)
      : world(testing::MugWorld(testing::PoseOnTable(0, 0, true_yaw), handle, obstacles)) {}

  PerceptionFunctions Perception() {
    PerceptionFunctions f;
    f.segment = [this](const Scan& scan, const Eigen::Vector3d&) {
      ++segment_calls;
      Segmentation s;
      s.observation =
          testing::Render(world, SensorOrigin(scan.view, rig), {0, 0, 0.8}, 0.004, 0.15, 0.001, 7);
      s.observation.view = scan.view;
      return s;
    };
    f.hypothesize = [this](const Observation&) {
      ++hypothesize_calls;
      HypothesisSet set;
      set.hypotheses = hypotheses;
      return set;
    };
    return f;
  }
};

Scan ScanAt(const ViewPose& v) {
  Scan s;
  s.view = v;
  return s;
}

DecisionParams Params() {
  DecisionParams p;
  p.utility_threshold = 0.85;
  return p;
}

// Every number a record holds is finite.
void ExpectFinite(const StepRecord& r) {
  EXPECT_TRUE(std::isfinite(r.mass) && std::isfinite(r.utility) &&
              std::isfinite(r.map_probability));
  EXPECT_TRUE(r.sensor_origin_W.allFinite());
  for (const auto& h : r.hypotheses) {
    for (double v :
         {h.p, h.p_normalised, h.z_m, h.pose.x_m, h.pose.y_m, h.pose.yaw_rad, h.weight.fitness_m,
          h.weight.fitness_weight, h.weight.weight, h.weight.unexplained_fraction,
          h.weight.unexplained_target_fraction, h.weight.p_before, h.weight.p_after}) {
      EXPECT_TRUE(std::isfinite(v));
    }
  }
  for (const auto& a : r.actions) {
    EXPECT_TRUE(std::isfinite(a.gain) && std::isfinite(a.cost) && std::isfinite(a.gain_per_cost));
  }
  EXPECT_TRUE(std::isfinite(r.grasp_share));
}

// Handle points of the true mug predicted visible from `view`.
int HandlePointsVisible(const Scene& scene, const ViewPose& view) {
  const Hypothesis& truth = scene.hypotheses[1];  // mug, yaw 0
  const BeliefParams params;
  const auto mask =
      PredictVisible(truth, MakeHypothesisGeometry(truth, params), SensorOrigin(view, scene.rig),
                     PrimitiveSet(scene.obstacles), params);
  const testing::Template mug = testing::MugTemplate();
  int n = 0;
  for (size_t i = 0; i < mug.p_O.size(); ++i) {
    if (mug.p_O[i].x() > testing::kHandleX0 + 1e-9 && std::abs(mug.p_O[i].y()) < 0.007)
      n += mask[i];
  }
  return n;
}

TEST(Recognizer, GreedyRevealsTheHiddenHandleThenGrasps) {
  Scene scene;
  Recognizer r(scene.classes, {0, 0, 0.8}, Params(), MakeGreedyPolicy(), scene.Perception());
  ASSERT_EQ(HandlePointsVisible(scene, kStart), 0);

  const Decision first = r.Step(ScanAt(kStart), kStart);
  ASSERT_EQ(first.kind, DecisionKind::kMoveTo) << first.message;
  const StepRecord& r0 = r.records()[0];
  EXPECT_LT(r0.utility, 0.85);
  // After the first view the cup and the mug whose handle is hidden are the two left.
  EXPECT_GT(r0.hypotheses[0].p_normalised, 0.3);
  EXPECT_GT(r0.hypotheses[1].p_normalised, 0.3);
  ASSERT_GE(r0.chosen_action, 0);
  EXPECT_TRUE(SameView(r0.actions[r0.chosen_action].view, first.view));
  // The chosen view is the best gain per cost, and it shows the handle.
  for (const auto& a : r0.actions)
    EXPECT_LE(a.gain_per_cost, r0.actions[r0.chosen_action].gain_per_cost);
  EXPECT_GE(HandlePointsVisible(scene, first.view), 5);
  // And the rendered scan from there holds handle points (beyond the body's radius).
  const Observation seen = scene.Perception().segment(ScanAt(first.view), {0, 0, 0.8}).observation;
  int handle_hits = 0;
  for (const auto& q : seen.target_W)
    handle_hits += q.head<2>().norm() > testing::kBodyRadius + 0.005;
  EXPECT_GE(handle_hits, 5);
  ExpectFinite(r0);

  const Decision second = r.Step(ScanAt(first.view), first.view);
  ASSERT_EQ(second.kind, DecisionKind::kGrasp) << second.message;
  EXPECT_EQ(second.class_name, "mug");
  EXPECT_EQ(second.hypothesis_index, 1);
  EXPECT_TRUE(second.X_WO.isApprox(scene.hypotheses[1].X_WO));
  EXPECT_TRUE(second.X_WG.isApprox(scene.hypotheses[1].X_WO * scene.classes[1].grasps[0].X_OG));
  const StepRecord& r1 = r.records()[1];
  EXPECT_GE(r1.utility, 0.85);
  EXPECT_GE(r1.pose_agreement, 0.85);  // the default rule also wants the survivors to agree
  EXPECT_NE(r1.hypotheses[0].weight.PenaltyReasons(), "");  // the cup cannot explain the handle
  EXPECT_TRUE(r1.grasps[0].feasible);
  ExpectFinite(r1);
  EXPECT_TRUE(r.finished());
  EXPECT_EQ(scene.hypothesize_calls, 1);
  EXPECT_EQ(scene.segment_calls, 3);  // two Steps and the check above
  // No Step after the final decision.
  EXPECT_EQ(r.Step(ScanAt(first.view), first.view).reason, GiveUpReason::kInvalidInput);
}

TEST(Recognizer, GraspShareRuleStopsWhenTheSurvivorsShareAGrasp) {
  // After the first view the cup and the mug with the hidden handle hold ~94% of the normalised
  // mass, and their rim grasps coincide: the grasp-share rule grasps at once, where f ≥ Q needs
  // the second view.
  Scene scene;
  DecisionParams p = Params();
  p.termination = TerminationRule::kGraspShare;
  p.utility_threshold = 0.9;
  Recognizer r(scene.classes, {0, 0, 0.8}, p, MakeGreedyPolicy(), scene.Perception());
  Decision d = r.Step(ScanAt(kStart), kStart);
  ASSERT_EQ(d.kind, DecisionKind::kGrasp) << d.message;
  EXPECT_EQ(d.grasp_name, "rim_top");
  EXPECT_GE(r.records()[0].grasp_share, 0.9);
  EXPECT_LT(r.records()[0].utility, 0.85);

  // Without a shared grasp (the mug only has its handle grasp) it looks again first.
  Scene other;
  other.classes[1].grasps.erase(other.classes[1].grasps.begin());
  Recognizer r2(other.classes, {0, 0, 0.8}, p, MakeGreedyPolicy(), other.Perception());
  d = r2.Step(ScanAt(kStart), kStart);
  ASSERT_EQ(d.kind, DecisionKind::kMoveTo);
  EXPECT_LT(r2.records()[0].grasp_share, 0.9);
  d = r2.Step(ScanAt(d.view), d.view);
  ASSERT_EQ(d.kind, DecisionKind::kGrasp) << d.message;
  EXPECT_EQ(d.class_name, "mug");
  EXPECT_EQ(d.grasp_name, "handle_side");
  EXPECT_GE(r2.records()[1].grasp_share, 0.9);
}

// Everything except wall times.
void ExpectSameRecords(const std::vector<StepRecord>& a, const std::vector<StepRecord>& b) {
  ASSERT_EQ(a.size(), b.size());
  for (size_t s = 0; s < a.size(); ++s) {
    EXPECT_TRUE(SameView(a[s].view, b[s].view));
    EXPECT_EQ(a[s].utility, b[s].utility);
    EXPECT_EQ(a[s].mass, b[s].mass);
    EXPECT_EQ(a[s].map_index, b[s].map_index);
    EXPECT_EQ(a[s].chosen_action, b[s].chosen_action);
    ASSERT_EQ(a[s].hypotheses.size(), b[s].hypotheses.size());
    for (size_t i = 0; i < a[s].hypotheses.size(); ++i) {
      EXPECT_EQ(a[s].hypotheses[i].p, b[s].hypotheses[i].p);
      EXPECT_EQ(a[s].hypotheses[i].weight.fitness_m, b[s].hypotheses[i].weight.fitness_m);
      EXPECT_EQ(a[s].hypotheses[i].weight.PenaltyReasons(),
                b[s].hypotheses[i].weight.PenaltyReasons());
    }
    ASSERT_EQ(a[s].actions.size(), b[s].actions.size());
    for (size_t k = 0; k < a[s].actions.size(); ++k) {
      EXPECT_EQ(a[s].actions[k].gain, b[s].actions[k].gain);
      EXPECT_EQ(a[s].actions[k].cost, b[s].actions[k].cost);
    }
    EXPECT_EQ(a[s].decision.kind, b[s].decision.kind);
    EXPECT_TRUE(a[s].decision.X_WG.isApprox(b[s].decision.X_WG, 0.0));
  }
}

std::vector<StepRecord> RunEpisode(Scene& scene, DecisionParams p, std::unique_ptr<Policy> policy,
                                   int max_steps = 20) {
  Recognizer r(scene.classes, {0, 0, 0.8}, p, std::move(policy), scene.Perception());
  ViewPose v = kStart;
  for (int i = 0; i < max_steps; ++i) {
    const Decision d = r.Step(ScanAt(v), v);
    if (d.kind != DecisionKind::kMoveTo) break;
    v = d.view;
  }
  return r.records();
}

TEST(Recognizer, SameRecordForOneOrTwoThreads) {
  for (const char* policy : {"greedy", "bfs", "random"}) {
    Scene a(0.7), b(0.7);  // a yaw between the hypotheses' yaws: a longer episode
    DecisionParams p1 = Params(), p2 = Params();
    p1.num_threads = 1;
    p2.num_threads = 2;
    p1.max_observations = p2.max_observations = 4;
    const auto ra = RunEpisode(a, p1, MakePolicy(policy));
    const auto rb = RunEpisode(b, p2, MakePolicy(policy));
    EXPECT_GE(ra.size(), 2u) << policy;
    ExpectSameRecords(ra, rb);
  }
}

// A view the robot cannot reach is not chosen: greedy takes the next best gain per cost, BFS
// the next view in its order; the refused views are recorded; when none is reachable, Step
// gives up with kNoFeasibleAction.
TEST(Recognizer, RefusedMovesAreChosenAgain) {
  // Greedy, free to move: the view it picks first.
  Scene free_scene;
  Recognizer free_run(free_scene.classes, {0, 0, 0.8}, Params(), MakeGreedyPolicy(),
                      free_scene.Perception());
  const Decision best = free_run.Step(ScanAt(kStart), kStart);
  ASSERT_EQ(best.kind, DecisionKind::kMoveTo);
  const StepRecord& free_record = free_run.records()[0];
  EXPECT_TRUE(free_record.refused_moves.empty());

  // The same with that view and one more refused.
  Scene scene;
  Recognizer r(scene.classes, {0, 0, 0.8}, Params(), MakeGreedyPolicy(), scene.Perception());
  std::vector<ViewPose> asked;
  int refusals = 0;
  r.SetMoveCheck([&](const ViewPose& to) {
    asked.push_back(to);
    if (refusals < 2) {
      ++refusals;
      return std::string("blocked on the way");
    }
    return std::string();
  });
  const Decision d = r.Step(ScanAt(kStart), kStart);
  ASSERT_EQ(d.kind, DecisionKind::kMoveTo) << d.message;
  const StepRecord& rec = r.records()[0];
  ASSERT_EQ(rec.refused_moves.size(), 2u);
  ASSERT_EQ(asked.size(), 3u);
  EXPECT_TRUE(SameView(rec.refused_moves[0].first, best.view));
  EXPECT_EQ(rec.refused_moves[0].second, "blocked on the way");
  EXPECT_TRUE(SameView(rec.refused_moves[1].first, asked[1]));
  EXPECT_TRUE(SameView(d.view, asked[2]));
  // The record's actions are all the candidates, gains unchanged; the chosen one indexes them
  // and is the best gain per cost among those not refused.
  ASSERT_EQ(rec.actions.size(), free_record.actions.size());
  for (size_t a = 0; a < rec.actions.size(); ++a) {
    EXPECT_EQ(rec.actions[a].gain, free_record.actions[a].gain);
  }
  ASSERT_GE(rec.chosen_action, 0);
  EXPECT_TRUE(SameView(rec.actions[rec.chosen_action].view, d.view));
  for (const auto& a : rec.actions) {
    const bool refused = SameView(a.view, asked[0]) || SameView(a.view, asked[1]);
    if (!refused) {
      EXPECT_LE(a.gain_per_cost, rec.actions[rec.chosen_action].gain_per_cost);
    }
  }
  EXPECT_GE(rec.actions[rec.chosen_action].gain_per_cost, 0.0);

  // BFS: the next view in breadth-first order after the refused one.
  {
    Scene bfs_scene;
    DecisionParams p = Params();
    p.grid.base_steps_each_side = 2;
    p.grid.torso_levels_m = {0.0, 0.2};
    Recognizer b(bfs_scene.classes, {0, 0, 0.8}, p, MakeBfsPolicy(), bfs_scene.Perception());
    const auto grid = MakeActionGrid(p.grid, kStart);
    const auto order = BreadthFirstOrder(p.grid, kStart);
    b.SetMoveCheck([&](const ViewPose& to) {
      return SameView(to, grid[order[1]]) ? std::string("no") : std::string();
    });
    const Decision next = b.Step(ScanAt(kStart), kStart);
    ASSERT_EQ(next.kind, DecisionKind::kMoveTo) << next.message;
    EXPECT_TRUE(SameView(next.view, grid[order[2]]));
    ASSERT_EQ(b.records()[0].refused_moves.size(), 1u);
  }

  // Nothing reachable.
  Scene stuck_scene;
  Recognizer stuck(stuck_scene.classes, {0, 0, 0.8}, Params(), MakeBfsPolicy(),
                   stuck_scene.Perception());
  stuck.SetMoveCheck([](const ViewPose&) { return std::string("walled in"); });
  const Decision none = stuck.Step(ScanAt(kStart), kStart);
  ASSERT_EQ(none.kind, DecisionKind::kGiveUp);
  EXPECT_EQ(none.reason, GiveUpReason::kNoFeasibleAction);
  EXPECT_NE(none.message.find("walled in"), std::string::npos) << none.message;
  EXPECT_EQ(stuck.records()[0].refused_moves.size(), stuck.records()[0].actions.size());
  EXPECT_EQ(stuck.records()[0].chosen_action, -1);
}

// The first scan's target cluster may be only part of the target; the rest, segmented as an
// obstacle, lies inside the footprint of the hypotheses just generated and joins the target
// before the first belief update (as on later scans), unless tracking is off.
TEST(Recognizer, FirstScanFragmentsOfTheTargetJoinIt) {
  for (const bool tracking : {true, false}) {
    Scene scene;
    PerceptionFunctions perception = scene.Perception();
    const auto render = perception.segment;
    int moved = 0;
    perception.segment = [&, render](const Scan& scan, const Eigen::Vector3d& hint) {
      Segmentation s = render(scan, hint);
      // The target's points with y > 0.01 become one obstacle cluster with a sphere.
      Observation& o = s.observation;
      std::vector<Eigen::Vector3d> kept;
      std::vector<int> cluster;
      for (const auto& q : o.target_W) {
        if (q.y() > 0.01) {
          cluster.push_back(static_cast<int>(o.obstacle_W.size()));
          o.obstacle_W.push_back(q);
        } else {
          kept.push_back(q);
        }
      }
      moved = static_cast<int>(cluster.size());
      o.target_W = kept;
      // The fragment is the one cluster, with its primitive (the render's box stays as
      // unclustered obstacle points).
      o.obstacle_clusters = {cluster};
      ObstaclePrimitive sphere;
      sphere.kind = ObstaclePrimitive::Kind::kSphere;
      sphere.center_W = Eigen::Vector3d(0.0, 0.03, 0.8);
      sphere.radius_m = 0.03;
      o.primitives = {sphere};
      return s;
    };
    DecisionParams p = Params();
    p.tracking.enabled = tracking;
    Recognizer r(scene.classes, {0, 0, 0.8}, p, MakeGreedyPolicy(), perception);
    r.Step(ScanAt(kStart), kStart);
    const StepRecord& rec = r.records()[0];
    ASSERT_GT(moved, 20);
    if (tracking) {
      EXPECT_EQ(rec.absorbed_clusters, 1);
      EXPECT_EQ(rec.absorbed_points, moved);
      ASSERT_NE(r.last_observation(), nullptr);
      EXPECT_EQ(rec.target_points, static_cast<int>(r.last_observation()->target_W.size()));
      EXPECT_TRUE(r.last_observation()->primitives.empty());  // the fragment's sphere went too
    } else {
      EXPECT_EQ(rec.absorbed_clusters, 0);
      ASSERT_EQ(r.last_observation()->primitives.size(), 1u);
      EXPECT_EQ(r.last_observation()->obstacle_clusters[0].size(), static_cast<size_t>(moved));
    }
  }
}

TEST(Recognizer, BfsVisitsViewsInTheDocumentedOrder) {
  Scene scene;
  DecisionParams p = Params();
  p.utility_threshold = 0.999;  // never confident: BFS walks on until the budget
  p.max_observations = 7;
  p.grid.base_steps_each_side = 2;
  p.grid.torso_levels_m = {0.0, 0.2};
  const auto records = RunEpisode(scene, p, MakeBfsPolicy());
  ASSERT_EQ(records.size(), 7u);
  const auto grid = MakeActionGrid(p.grid, kStart);
  const auto order = BreadthFirstOrder(p.grid, kStart);
  ASSERT_TRUE(SameView(grid[order[0]], kStart));
  for (size_t s = 0; s + 1 < records.size(); ++s) {
    ASSERT_EQ(records[s].decision.kind, DecisionKind::kMoveTo);
    EXPECT_TRUE(SameView(records[s].decision.view, grid[order[s + 1]])) << "step " << s;
    EXPECT_TRUE(SameView(records[s + 1].view, grid[order[s + 1]]));
  }
  EXPECT_EQ(records.back().decision.reason, GiveUpReason::kBudgetExhausted);
  // Costs follow eq. 10 from the current view.
  for (const auto& r : records) {
    for (const auto& a : r.actions) {
      EXPECT_DOUBLE_EQ(a.cost, ActionCost(r.view, a.view, p.cost));
    }
  }
}

TEST(Recognizer, RandomPolicyIsSeeded) {
  auto moves = [](std::uint64_t seed) {
    Scene scene;
    DecisionParams p = Params();
    p.utility_threshold = 0.999;
    p.max_observations = 5;
    p.seed = seed;
    p.record_gains_for_all_policies = false;
    std::vector<ViewPose> views;
    for (const auto& r : RunEpisode(scene, p, MakeRandomPolicy())) views.push_back(r.view);
    return views;
  };
  const auto a = moves(1), b = moves(1), c = moves(2), d = moves(3);
  ASSERT_EQ(a.size(), 5u);
  for (size_t i = 0; i < a.size(); ++i) EXPECT_TRUE(SameView(a[i], b[i]));
  auto same = [](const std::vector<ViewPose>& x, const std::vector<ViewPose>& y) {
    for (size_t i = 0; i < x.size(); ++i) {
      if (!SameView(x[i], y[i])) return false;
    }
    return true;
  };
  EXPECT_FALSE(same(a, c) && same(a, d));
}

TEST(Recognizer, GivesUpWhenNothingIsInformative) {
  // The paper's rules: f ≥ Q (never, p stays near 1) and give up when every Δ_f is 0.
  Scene scene;
  scene.hypotheses = {scene.hypotheses[1]};  // one hypothesis: no view can prune another
  scene.hypotheses[0].p = 1.0;
  DecisionParams params = Params();
  params.termination = TerminationRule::kUtilityAndAgreement;
  params.zero_gain_fallback = ZeroGainFallback::kGiveUp;
  Recognizer r(scene.classes, {0, 0, 0.8}, params, MakeGreedyPolicy(), scene.Perception());
  const Decision d = r.Step(ScanAt(kStart), kStart);
  EXPECT_EQ(d.kind, DecisionKind::kGiveUp);
  EXPECT_EQ(d.reason, GiveUpReason::kNothingInformative);
  for (const auto& a : r.records()[0].actions) EXPECT_EQ(a.gain, 0.0);
  ExpectFinite(r.records()[0]);
}

TEST(Recognizer, ACertainBeliefGrasps) {
  // One hypothesis, the true mug, that explains the view: the belief is certain though f ≈ 0.
  Scene scene;
  scene.hypotheses = {scene.hypotheses[1]};
  scene.hypotheses[0].p = 1.0;
  Recognizer r(scene.classes, {0, 0, 0.8}, Params(), MakeGreedyPolicy(), scene.Perception());
  const Decision d = r.Step(ScanAt(kStart), kStart);
  ASSERT_EQ(d.kind, DecisionKind::kGrasp) << d.message;
  EXPECT_EQ(d.class_name, "mug");
  EXPECT_LT(r.records()[0].utility, 0.5);
  EXPECT_DOUBLE_EQ(r.records()[0].pose_agreement, 1.0);
  // The same belief where the mug does not explain the view (turned so that its handle stands
  // where the laser sees table): not certain, so no grasp.
  Scene wrong;
  wrong.hypotheses = {wrong.hypotheses[3]};  // 90° off
  wrong.hypotheses[0].p = 1.0;
  Recognizer w(wrong.classes, {0, 0, 0.8}, Params(), MakeGreedyPolicy(), wrong.Perception());
  const Decision dw = w.Step(ScanAt(kStart), kStart);
  EXPECT_NE(dw.kind, DecisionKind::kGrasp);
  EXPECT_NE(w.records()[0].hypotheses[0].weight.PenaltyReasons(), "");
}

TEST(Recognizer, ZeroGainFallsBackToTheFarthestViewPerCost) {
  // Two classes of the same shape: no view can tell them apart (every Δ_f is 0) and the belief
  // stays split, so it is not certain. Greedy then looks from the view farthest in base angle
  // from the observed ones per unit cost instead of giving up.
  Scene scene;
  scene.classes.push_back(scene.classes[0]);
  scene.classes[2].name = "cup_twin";
  Hypothesis twin = scene.hypotheses[0];
  twin.class_name = "cup_twin";
  twin.class_index = 2;
  scene.hypotheses = {scene.hypotheses[0], twin};
  for (Hypothesis& h : scene.hypotheses) h.p = 0.5;
  Scene cup_scene(0.0, /*handle=*/false);
  cup_scene.classes = scene.classes;
  cup_scene.hypotheses = scene.hypotheses;
  Recognizer r(cup_scene.classes, {0, 0, 0.8}, Params(), MakeGreedyPolicy(),
               cup_scene.Perception());
  const Decision d = r.Step(ScanAt(kStart), kStart);
  ASSERT_EQ(d.kind, DecisionKind::kMoveTo) << d.message;
  const StepRecord& r0 = r.records()[0];
  for (const auto& a : r0.actions) EXPECT_EQ(a.gain, 0.0);
  EXPECT_NE(r0.policy_reason.find("zero_gain_fallback"), std::string::npos);
  double best = -1.0;
  for (const auto& a : r0.actions) {
    best = std::max(
        best, std::abs(AngleDifference(a.view.base_angle_rad, kStart.base_angle_rad)) / a.cost);
  }
  const auto& chosen = r0.actions[r0.chosen_action];
  EXPECT_DOUBLE_EQ(
      std::abs(AngleDifference(chosen.view.base_angle_rad, kStart.base_angle_rad)) / chosen.cost,
      best);
  EXPECT_GT(std::abs(AngleDifference(chosen.view.base_angle_rad, kStart.base_angle_rad)), 0.5);
  // With the paper's rule it gives up.
  DecisionParams paper = Params();
  paper.zero_gain_fallback = ZeroGainFallback::kGiveUp;
  Recognizer g(cup_scene.classes, {0, 0, 0.8}, paper, MakeGreedyPolicy(), cup_scene.Perception());
  EXPECT_EQ(g.Step(ScanAt(kStart), kStart).reason, GiveUpReason::kNothingInformative);
}

TEST(Recognizer, BadInputIsAStatus) {
  {  // no hypotheses
    Scene scene;
    scene.hypotheses.clear();
    Recognizer r(scene.classes, {0, 0, 0.8}, Params(), MakeGreedyPolicy(), scene.Perception());
    EXPECT_EQ(r.Step(ScanAt(kStart), kStart).reason, GiveUpReason::kNoHypotheses);
  }
  {  // every p zero (or not a number)
    Scene scene;
    for (auto& h : scene.hypotheses) h.p = 0.0;
    scene.hypotheses[2].p = std::nan("");
    Recognizer r(scene.classes, {0, 0, 0.8}, Params(), MakeGreedyPolicy(), scene.Perception());
    EXPECT_EQ(r.Step(ScanAt(kStart), kStart).reason, GiveUpReason::kBeliefEmpty);
    ExpectFinite(r.records()[0]);
  }
  {  // perception fails on the first scan
    Scene scene;
    PerceptionFunctions f = scene.Perception();
    f.segment = [](const Scan&, const Eigen::Vector3d&) {
      Segmentation s;
      s.status = PerceptionStatus::kNoTablePlane;
      s.message = "no plane";
      return s;
    };
    Recognizer r(scene.classes, {0, 0, 0.8}, Params(), MakeGreedyPolicy(), f);
    const Decision d = r.Step(ScanAt(kStart), kStart);
    EXPECT_EQ(d.reason, GiveUpReason::kPerceptionFailed);
    EXPECT_NE(d.message.find("no plane"), std::string::npos);
  }
  {  // no feasible view: every torso level is outside the limits
    Scene scene;
    DecisionParams p = Params();
    p.grid.torso_levels_m = {0.5};
    Recognizer r(scene.classes, {0, 0, 0.8}, p, MakeGreedyPolicy(), scene.Perception());
    EXPECT_EQ(r.Step(ScanAt(kStart), kStart).reason, GiveUpReason::kNoFeasibleAction);
  }
  {  // the budget
    Scene scene;
    DecisionParams p = Params();
    p.max_observations = 1;
    Recognizer r(scene.classes, {0, 0, 0.8}, p, MakeGreedyPolicy(), scene.Perception());
    EXPECT_EQ(r.Step(ScanAt(kStart), kStart).reason, GiveUpReason::kBudgetExhausted);
  }
  {  // a malformed scan
    Scene scene;
    Recognizer r(scene.classes, {0, 0, 0.8}, Params(), MakeGreedyPolicy(), scene.Perception());
    Scan s = ScanAt(kStart);
    s.p_W.emplace_back(0, 0, 0);
    EXPECT_EQ(r.Step(s, kStart).reason, GiveUpReason::kInvalidInput);
  }
  {  // non-finite points in the observation are skipped, never propagated
    Scene scene;
    PerceptionFunctions f = scene.Perception();
    auto inner = f.segment;
    f.segment = [inner](const Scan& scan, const Eigen::Vector3d& hint) {
      Segmentation s = inner(scan, hint);
      s.observation.target_W.emplace_back(std::nan(""), 0, 0);
      s.observation.obstacle_W.emplace_back(0, std::nan(""), 0);
      s.observation.table_W.emplace_back(0, 0, std::numeric_limits<double>::infinity());
      return s;
    };
    Recognizer r(scene.classes, {0, 0, 0.8}, Params(), MakeGreedyPolicy(), f);
    EXPECT_EQ(r.Step(ScanAt(kStart), kStart).kind, DecisionKind::kMoveTo);
    ExpectFinite(r.records()[0]);
  }
}

TEST(Recognizer, InvalidParametersThrow) {
  Scene scene;
  for (double q : {0.0, 1.0, 1.5, -0.1, std::nan("")}) {
    DecisionParams p = Params();
    p.utility_threshold = q;
    try {
      Recognizer r(scene.classes, {0, 0, 0.8}, p, MakeGreedyPolicy(), scene.Perception());
      ADD_FAILURE() << "Q = " << q << " accepted";
    } catch (const std::invalid_argument& e) {
      EXPECT_NE(std::string(e.what()).find("utility_threshold"), std::string::npos);
    }
  }
  EXPECT_THROW(Recognizer(scene.classes, {0, 0, 0.8}, Params(), nullptr, scene.Perception()),
               std::invalid_argument);
  EXPECT_THROW(Recognizer(scene.classes, {0, 0, 0.8}, Params(), MakeGreedyPolicy(), {}),
               std::invalid_argument);
  EXPECT_EQ(MakePolicy("nope"), nullptr);
  for (const auto& name : PolicyNames()) EXPECT_EQ(MakePolicy(name)->name(), name);
}

TEST(EvaluateGrasps, FiltersReachTableApproachAndObstacles) {
  const auto classes = testing::CupAndMugClasses();
  const Hypothesis mug = testing::CupVsMugBelief()[1];
  Observation o;
  o.table_plane_W = Eigen::Vector4d(0, 0, 1, -testing::kTableZ);
  GraspParams params;
  auto grasps = EvaluateGrasps(mug, classes[1], o, params);
  ASSERT_EQ(grasps.size(), 2u);
  EXPECT_TRUE(grasps[0].feasible) << grasps[0].reason;
  EXPECT_TRUE(grasps[1].feasible) << grasps[1].reason;
  EXPECT_TRUE(grasps[0].X_WG.isApprox(mug.X_WO * classes[1].grasps[0].X_OG));
  // Obstacle points where the handle grasp's palm goes.
  for (int i = 0; i < 5; ++i)
    o.obstacle_W.push_back(mug.X_WO * Eigen::Vector3d(0.15, 0, 0.05 + 0.002 * i));
  grasps = EvaluateGrasps(mug, classes[1], o, params);
  EXPECT_TRUE(grasps[0].feasible);
  EXPECT_EQ(grasps[1].reason, "obstacle_points");
  // An obstacle primitive there instead.
  o.obstacle_W.clear();
  o.primitives = {
      testing::BoxPrimitive(mug.X_WO * Eigen::Vector3d(0.15, 0, 0.05), 0.0, {0.02, 0.02, 0.02})};
  EXPECT_EQ(EvaluateGrasps(mug, classes[1], o, params)[1].reason, "obstacle_primitive");
  o.primitives.clear();
  // A table 4 cm higher cuts through the handle grasp's palm (z from 0.77 to 0.83).
  o.table_plane_W = Eigen::Vector4d(0, 0, 1, -(testing::kTableZ + 0.04));
  EXPECT_EQ(EvaluateGrasps(mug, classes[1], o, params)[1].reason, "table");
  o.table_plane_W = Eigen::Vector4d(0, 0, 1, -testing::kTableZ);
  // Out of the reach band.
  params.reach_z_max_m = 0.8;
  EXPECT_EQ(EvaluateGrasps(mug, classes[1], o, params)[0].reason, "reach");
  params = GraspParams{};
  // The mug upside down: the rim grasp approaches from below.
  Hypothesis flipped = mug;
  flipped.X_WO.linear() = Eigen::AngleAxisd(kPi, Eigen::Vector3d::UnitX()).toRotationMatrix();
  flipped.X_WO.translation().z() = testing::kTableZ + testing::kBodyHeight;
  EXPECT_EQ(EvaluateGrasps(flipped, classes[1], o, params)[0].reason, "approach");
  EXPECT_TRUE(SameGrasp(grasps[0].X_WG, grasps[0].X_WG, params));
  Eigen::Isometry3d moved = grasps[0].X_WG;
  moved.translation().x() += 0.02;
  EXPECT_FALSE(SameGrasp(grasps[0].X_WG, moved, params));
}

// Step is Observe then Select: a caller that chooses, with SelectView, the views the greedy
// policy chose gets the same records (its own reason recorded instead of the policy's).
TEST(Recognizer, SelectViewWithThePolicysChoicesReproducesStep) {
  Scene a(0.7), b(0.7);
  DecisionParams p = Params();
  p.max_observations = 4;
  const std::vector<StepRecord> reference = RunEpisode(a, p, MakeGreedyPolicy());
  ASSERT_GE(reference.size(), 2u);
  Recognizer r(b.classes, {0, 0, 0.8}, p, MakeGreedyPolicy(), b.Perception());
  ViewPose v = kStart;
  for (const StepRecord& expected : reference) {
    std::optional<Decision> d = r.Observe(ScanAt(v), v);
    if (!d) {
      ASSERT_TRUE(r.awaiting_choice());
      ASSERT_NE(r.pending_record(), nullptr);
      EXPECT_TRUE(r.gains_computed());
      const std::vector<ActionGain> candidates = r.candidate_actions();
      ASSERT_EQ(candidates.size(), expected.actions.size());
      for (size_t i = 0; i < candidates.size(); ++i) {
        EXPECT_EQ(candidates[i].gain, expected.actions[i].gain);
        EXPECT_EQ(candidates[i].cost, expected.actions[i].cost);
      }
      ASSERT_EQ(expected.decision.kind, DecisionKind::kMoveTo);
      d = r.SelectView(expected.decision.view, "the caller's");
      ASSERT_TRUE(d.has_value());
      EXPECT_FALSE(r.awaiting_choice());
      EXPECT_EQ(r.records().back().chosen_action, expected.chosen_action);
      EXPECT_EQ(r.records().back().policy_reason, "the caller's");
    }
    ASSERT_EQ(d->kind, expected.decision.kind);
    if (d->kind != DecisionKind::kMoveTo) break;
    v = d->view;
  }
  ExpectSameRecords(reference, r.records());
}

// The halves in the wrong order are a programming error, not data: they throw.
TEST(Recognizer, HalvesOutOfOrderThrow) {
  Scene scene;
  Recognizer r(scene.classes, {0, 0, 0.8}, Params(), MakeGreedyPolicy(), scene.Perception());
  EXPECT_THROW(r.Select(), std::logic_error);
  EXPECT_THROW(r.SelectView(kStart), std::logic_error);
  ASSERT_FALSE(r.Observe(ScanAt(kStart), kStart).has_value());
  EXPECT_THROW(r.Observe(ScanAt(kStart), kStart), std::logic_error);
  EXPECT_THROW(r.SelectView(kStart), std::invalid_argument);  // observed: not a candidate
  EXPECT_TRUE(r.awaiting_choice());
  EXPECT_TRUE(r.records().empty());
  EXPECT_EQ(r.Select().kind, DecisionKind::kMoveTo);
  EXPECT_EQ(r.records().size(), 1u);
}

// A caller's view the move check refuses is recorded and leaves the candidates; the caller
// chooses again; the step's chosen_action indexes the actions as recorded.
TEST(Recognizer, SelectViewRefusedByTheMoveCheckIsChosenAgain) {
  Scene scene;
  Recognizer r(scene.classes, {0, 0, 0.8}, Params(), MakeBfsPolicy(), scene.Perception());
  ASSERT_FALSE(r.Observe(ScanAt(kStart), kStart).has_value());
  const std::vector<ActionGain> candidates = r.candidate_actions();
  ASSERT_GE(candidates.size(), 3u);
  EXPECT_FALSE(r.gains_computed());  // BFS needs no gains
  const ViewPose blocked = candidates[0].view;
  r.SetMoveCheck([blocked](const ViewPose& to) {
    return SameView(to, blocked) ? std::string("an object is in the way") : std::string();
  });
  EXPECT_FALSE(r.SelectView(blocked).has_value());
  ASSERT_TRUE(r.awaiting_choice());
  ASSERT_EQ(r.pending_record()->refused_moves.size(), 1u);
  EXPECT_EQ(r.pending_record()->refused_moves[0].second, "an object is in the way");
  EXPECT_EQ(r.candidate_actions().size(), candidates.size() - 1);
  EXPECT_THROW(r.SelectView(blocked), std::invalid_argument);
  const std::optional<Decision> d = r.SelectView(candidates[2].view);
  ASSERT_TRUE(d.has_value());
  EXPECT_EQ(d->kind, DecisionKind::kMoveTo);
  EXPECT_TRUE(SameView(d->view, candidates[2].view));
  EXPECT_EQ(r.records().back().chosen_action, 2);
  EXPECT_EQ(r.records().back().refused_moves.size(), 1u);
}

// The real perception wired in: an empty scan is reported by Segment and becomes a GiveUp with
// its message; a scan of nothing but a table finds no target cluster.
TEST(MakePerceptionFunctions, CallsThePerceptionLibrary) {
  const auto classes = testing::CupAndMugClasses();
  const PerceptionParams params;
  const PreparedDatabase prepared;  // never reached: segmentation fails first
  PerceptionFunctions f = MakePerceptionFunctions(classes, prepared, params);
  const Segmentation empty = f.segment(ScanAt(kStart), {0, 0, 0.8});
  EXPECT_EQ(empty.status, PerceptionStatus::kEmptyCloud);
  Recognizer r(classes, {0, 0, 0.8}, Params(), MakeGreedyPolicy(), f);
  const Decision d = r.Step(ScanAt(kStart), kStart);
  EXPECT_EQ(d.reason, GiveUpReason::kPerceptionFailed);
  EXPECT_EQ(r.records()[0].perception_status, PerceptionStatus::kEmptyCloud);
  EXPECT_FALSE(d.message.empty());
}

}  // namespace
}  // namespace vantage::planner
