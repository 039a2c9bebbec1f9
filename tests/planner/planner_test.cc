#include "planner/planner.h"

#include <gtest/gtest.h>

#include <fstream>
#include <stdexcept>
#include <string>

#include "planner/decision/params_yaml.h"
#include "planner/decision/record_json.h"

namespace vantage::planner {
namespace {

std::filesystem::path WriteFile(const std::string& name, const std::string& text) {
  const std::filesystem::path path = std::filesystem::path(::testing::TempDir()) / name;
  std::ofstream(path) << text;
  return path;
}

std::string MessageOf(const std::function<void()>& f) {
  try {
    f();
  } catch (const std::exception& e) {
    return e.what();
  }
  return "";
}

TEST(LoadPlannerParams, NoFileGivesTheDefaults) {
  const PlannerParams p = LoadPlannerParams(std::nullopt);
  EXPECT_EQ(ToYaml(p.perception), ToYaml(PerceptionParams{}));
  EXPECT_EQ(ToYaml(p.decision), ToYaml(DecisionParams{}));
}

TEST(LoadPlannerParams, ReadsBothSections) {
  const auto path = WriteFile("planner_params.yaml",
                              "perception: {fitness_threshold_m: 0.011}\n"
                              "decision: {utility_threshold: 0.75, max_observations: 7}\n");
  const PlannerParams p = LoadPlannerParams(path);
  EXPECT_DOUBLE_EQ(p.perception.fitness_threshold_m, 0.011);
  EXPECT_DOUBLE_EQ(p.decision.utility_threshold, 0.75);
  EXPECT_EQ(p.decision.max_observations, 7);
}

TEST(LoadPlannerParams, BadInputNamesTheFileAndField) {
  const auto unknown = WriteFile("planner_unknown.yaml", "planning: {}\n");
  EXPECT_NE(MessageOf([&] { LoadPlannerParams(unknown); }).find("unknown key 'planning'"),
            std::string::npos);
  const auto field = WriteFile("planner_field.yaml", "decision: {no_such_field: 1}\n");
  const std::string message = MessageOf([&] { LoadPlannerParams(field); });
  EXPECT_NE(message.find(field.string()), std::string::npos) << message;
  EXPECT_NE(message.find("no_such_field"), std::string::npos) << message;
  EXPECT_NE(MessageOf([] {
              LoadPlannerParams(std::filesystem::path("/nonexistent/p.yaml"));
            }).find("params file not found: /nonexistent/p.yaml"),
            std::string::npos);
}

TEST(Ablation, NamesRoundTripAndUnknownOnesAreRefused) {
  const std::vector<std::string> names = AblationNames();
  ASSERT_EQ(names.size(), 3u);
  for (const std::string& n : names) EXPECT_EQ(ToString(ParseAblation(n)), n);
  EXPECT_EQ(MessageOf([] { ParseAblation("no-table"); }),
            "unknown ablation 'no-table' (known: oracle-segmentation, no-priors, no-symmetry)");
}

TEST(ApplyRunSettings, SetsWhatTheRunDecides) {
  PlannerParams file;
  file.decision.max_observations = 6;
  RunSettings settings;
  settings.threads = 3;
  settings.seed = 42;
  PlannerParams p = ApplyRunSettings(file, settings);
  EXPECT_EQ(p.perception.threads, 3);
  EXPECT_EQ(p.decision.num_threads, 3);
  EXPECT_EQ(p.decision.seed, 42u);
  EXPECT_EQ(p.decision.max_observations, 6);  // 0: the file's budget
  EXPECT_TRUE(p.decision.belief.use_priors);
  EXPECT_EQ(p.perception.symmetric_poses, file.perception.symmetric_poses);
  settings.max_observations = 2;
  settings.ablations = {Ablation::kNoPriors, Ablation::kNoSymmetry};
  p = ApplyRunSettings(file, settings);
  EXPECT_EQ(p.decision.max_observations, 2);
  EXPECT_FALSE(p.decision.belief.use_priors);
  EXPECT_EQ(p.perception.symmetric_poses, 1);
}

TEST(MakeNamedPolicy, KnownNamesAndAnError) {
  for (const std::string& n : PolicyNames()) EXPECT_EQ(MakeNamedPolicy(n)->name(), n);
  EXPECT_EQ(MessageOf([] { MakeNamedPolicy("best"); }),
            "unknown policy 'best' (known: greedy, bfs, random)");
}

// The recognizer gets the decision parameters with the caller's rig, and the real perception:
// with oracle labels the scan is segmented by them (one label per point, so a scan whose
// labels do not match throws), without them by Segment (an empty scan: perception failed).
TEST(MakeRecognizer, WiresParametersRigAndPerception) {
  const ObjectDatabase database = ObjectDatabase::Load(DefaultObjectDatabaseDir());
  PreparationCache preparations;
  PlannerParams params;
  params.decision.utility_threshold = 0.8;
  RecognizerSetup setup;
  setup.hint_W = {0, 0, 0.8};
  setup.rig.base_circle_radius_m = 1.25;
  std::unique_ptr<Recognizer> r =
      MakeRecognizer(database, preparations, params, MakeBfsPolicy(), setup);
  EXPECT_DOUBLE_EQ(r->params().utility_threshold, 0.8);
  EXPECT_DOUBLE_EQ(r->params().rig.base_circle_radius_m, 1.25);
  EXPECT_EQ(r->policy().name(), "bfs");
  Scan empty;
  const Decision d = r->Step(empty, ViewPose{});
  EXPECT_EQ(d.reason, GiveUpReason::kPerceptionFailed);
  EXPECT_EQ(r->records()[0].perception_status, PerceptionStatus::kEmptyCloud);
  EXPECT_EQ(preparations.size(), 0u);  // registration was never reached

  const std::vector<int> labels = {1, 1};  // two labels for an empty scan
  setup.oracle_labels = &labels;
  std::unique_ptr<Recognizer> oracle =
      MakeRecognizer(database, preparations, params, MakeBfsPolicy(), setup);
  EXPECT_THROW(oracle->Step(empty, ViewPose{}), std::invalid_argument);
}

TEST(RecordJson, StepDecisionAndViews) {
  StepRecord r;
  r.perception_status = PerceptionStatus::kOk;
  r.target_points = 12;
  r.class_fitness_m = {{"mug", 0.004}, {"cup", -1.0}};
  r.utility = 0.5;
  ActionGain a;
  a.view = {0.5, 0.1};
  a.gain = 0.2;
  a.cost = 2.0;
  a.gain_per_cost = 0.1;
  r.actions = {a};
  r.chosen_action = 0;
  r.refused_moves = {{ViewPose{1.0, 0.0}, "blocked"}};
  const Json j = StepRecordJson(r);
  EXPECT_EQ(j["perception"]["status"], "ok");
  EXPECT_EQ(j["perception"]["target_points"], 12);
  EXPECT_EQ(j["class_fitness_m"]["cup"], -1.0);
  EXPECT_EQ(j["f"], 0.5);
  EXPECT_TRUE(j["refinement"].is_null());
  EXPECT_EQ(j["actions"][0]["delta_f_per_cost"], 0.1);
  EXPECT_EQ(j["actions"][0]["view"]["torso_m"], 0.1);
  EXPECT_EQ(j["refused_moves"][0]["reason"], "blocked");
  EXPECT_EQ(j.begin().key(), "perception");
  EXPECT_EQ((--j.end()).key(), "grasps");

  Decision give_up;
  give_up.kind = DecisionKind::kGiveUp;
  give_up.reason = GiveUpReason::kBeliefEmpty;
  give_up.message = "every hypothesis has probability 0";
  EXPECT_EQ(
      DecisionJson(give_up).dump(),
      R"({"kind":"give_up","reason":"belief_empty","message":"every hypothesis has probability 0"})");
  Decision grasp;
  grasp.kind = DecisionKind::kGrasp;
  grasp.class_name = "mug";
  grasp.grasp_name = "top";
  grasp.X_WO.translation() = Eigen::Vector3d(0.1, 0.2, 0.3);
  const Json g = DecisionJson(grasp);
  EXPECT_EQ(g["class"], "mug");
  EXPECT_EQ(g["X_WO"]["position"][2], 0.3);
  EXPECT_EQ(g["X_WO"]["quaternion_wxyz"][0], 1.0);
  EXPECT_EQ(g["grasp"], "top");
}

}  // namespace
}  // namespace vantage::planner
