#include "planner/decision/params_yaml.h"

#include <gtest/gtest.h>
#include <yaml-cpp/yaml.h>

#include <stdexcept>
#include <string>

namespace vantage::planner {
namespace {

std::string ErrorOf(const std::string& yaml) {
  DecisionParams p;
  try {
    ApplyDecisionYaml(YAML::Load(yaml), "p.yaml: decision", p);
  } catch (const std::runtime_error& e) {
    return e.what();
  }
  return "";
}

TEST(DecisionParamsYaml, SectionsTopLevelAndLegacyFlatNames) {
  DecisionParams p;
  ApplyDecisionYaml(YAML::Load("utility_threshold: 0.95\n"
                               "termination: grasp-share\n"
                               "gain_min_relative_p: 0.0\n"
                               "belief: {fitness_threshold_m: 0.02, fitness_tolerance_m: 0.004}\n"
                               "grid: {torso_levels_m: [0.0, 0.3]}\n"
                               "c_0: 3.5\n"),
                    "p.yaml", p);
  EXPECT_DOUBLE_EQ(p.utility_threshold, 0.95);
  EXPECT_EQ(p.termination, TerminationRule::kGraspShare);
  EXPECT_DOUBLE_EQ(p.gain_min_relative_p, 0.0);
  EXPECT_DOUBLE_EQ(p.belief.fitness_threshold_m, 0.02);
  EXPECT_DOUBLE_EQ(p.belief.fitness_tolerance_m, 0.004);
  ASSERT_EQ(p.grid.torso_levels_m.size(), 2u);
  EXPECT_DOUBLE_EQ(p.grid.torso_levels_m[1], 0.3);
  EXPECT_DOUBLE_EQ(p.cost.c_0, 3.5);  // the older flat name still reads into cost
  // Untouched fields keep their defaults.
  EXPECT_DOUBLE_EQ(p.cost.c_theta_per_rad, DecisionParams{}.cost.c_theta_per_rad);
}

TEST(DecisionParamsYaml, RoundTripsEveryField) {
  DecisionParams a;
  a.utility_threshold = 0.8;
  a.max_observations = 4;
  a.belief.prior_penalty = 0.2;
  a.grasp.reach_z_max_m = 1.2;
  a.utility_max_points = 100;
  DecisionParams b;
  ApplyDecisionYaml(YAML::Load(ToYaml(a)), "round trip", b);
  EXPECT_EQ(ToYaml(a), ToYaml(b));
  EXPECT_DOUBLE_EQ(b.utility_threshold, 0.8);
  EXPECT_EQ(b.max_observations, 4);
  EXPECT_DOUBLE_EQ(b.belief.prior_penalty, 0.2);
  EXPECT_DOUBLE_EQ(b.grasp.reach_z_max_m, 1.2);
  EXPECT_EQ(b.utility_max_points, 100);
}

TEST(DecisionParamsYaml, ErrorsNameTheFileAndField) {
  EXPECT_NE(ErrorOf("belief: {fitnes_threshold_m: 0.01}")
                .find("p.yaml: decision.belief.fitnes_threshold_m: unknown field"),
            std::string::npos);
  EXPECT_NE(ErrorOf("utility_threshold: high").find("decision.utility_threshold"),
            std::string::npos);
  EXPECT_NE(ErrorOf("termination: sometimes").find("is not agreement, utility"), std::string::npos);
  EXPECT_NE(ErrorOf("zero_gain_fallback: maybe").find("is not explore or give-up"),
            std::string::npos);
  EXPECT_EQ(ErrorOf("termination: agreement"), "");
  EXPECT_EQ(ErrorOf("zero_gain_fallback: give-up"), "");
  EXPECT_NE(ErrorOf("utility_threshold: 1.5").find("outside (0, 1)"), std::string::npos);
  EXPECT_NE(ErrorOf("belief: {fitness_tolerance_m: -0.001}").find("fitness_tolerance_m"),
            std::string::npos);
  EXPECT_EQ(ErrorOf("max_observations: 3"), "");
}

// Before: NaN and infinity passed (refine_max_move_m: .inf, reach_z_max_m: .inf, torso levels of
// .nan), and the action grid and observation budget had no upper bound.
TEST(DecisionParamsYaml, RefusesNonFiniteAndUnboundedValues) {
  EXPECT_EQ(ErrorOf("refine_max_move_m: .inf"),
            "p.yaml: decision.refine_max_move_m: '.inf' is not finite");
  EXPECT_EQ(ErrorOf("grasp: {reach_z_max_m: .nan}"),
            "p.yaml: decision.grasp.reach_z_max_m: '.nan' is not finite");
  EXPECT_EQ(ErrorOf("grid: {torso_levels_m: [0.1, .nan]}"),
            "p.yaml: decision.grid.torso_levels_m: a value is not finite");
  EXPECT_NE(ErrorOf("cost: {c_0: .inf}").find("not finite"), std::string::npos);
  EXPECT_NE(ErrorOf("grid: {base_steps_each_side: 100000}").find("is outside [0, 100]"),
            std::string::npos);
  EXPECT_NE(ErrorOf("max_observations: 1000000").find("is outside [1, 1000]"), std::string::npos);
  EXPECT_EQ(ErrorOf("grid: {base_steps_each_side: 100}\nmax_observations: 1000"), "");
  // The tracking and birth parameters: bounded moves, weights in [0, 1].
  EXPECT_NE(ErrorOf("track_max_move_m: 2").find("track_max_move_m"), std::string::npos);
  EXPECT_NE(ErrorOf("track_max_turn_rad: -0.1").find("track_max_turn_rad"), std::string::npos);
  EXPECT_NE(ErrorOf("birth_fitness_weight: 1.5").find("birth_fitness_weight"), std::string::npos);
  EXPECT_NE(ErrorOf("certain_min_fitness_weight: -1").find("certain_min_fitness_weight"),
            std::string::npos);
  EXPECT_EQ(ErrorOf("track_max_move_m: 0.05\ntrack_max_turn_rad: 0.5\nbirth_fitness_weight: 0"),
            "");
}

}  // namespace
}  // namespace vantage::planner
