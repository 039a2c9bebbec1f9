#include "sim/campaign/summary.h"

#include <gtest/gtest.h>

#include <cmath>
#include <nlohmann/json.hpp>

namespace vantage::sim {
namespace {

TEST(WilsonInterval, MatchesTheClosedForm) {
  // 8 of 10 at z = 1.96: centre 0.71674, half-width 0.22658.
  const auto [lo, hi] = WilsonInterval(8, 10);
  EXPECT_NEAR(lo, 0.49016, 1e-5);
  EXPECT_NEAR(hi, 0.94331, 1e-5);
}

TEST(WilsonInterval, StaysInsideZeroOne) {
  const auto [lo0, hi0] = WilsonInterval(0, 20);
  EXPECT_EQ(lo0, 0.0);
  EXPECT_NEAR(hi0, 0.16113, 1e-5);
  const auto [lo1, hi1] = WilsonInterval(20, 20);
  EXPECT_NEAR(lo1, 0.83887, 1e-5);
  EXPECT_EQ(hi1, 1.0);
  const auto [lo, hi] = WilsonInterval(0, 0);
  EXPECT_EQ(lo, 0.0);
  EXPECT_EQ(hi, 1.0);
}

TEST(BootstrapRatioInterval, IsDegenerateForAConstantRatio) {
  const std::vector<double> a{1, 2, 3, 4}, b{2, 4, 6, 8};
  const auto [lo, hi] = BootstrapRatioInterval(a, b, 500, 7);
  EXPECT_DOUBLE_EQ(lo, 0.5);
  EXPECT_DOUBLE_EQ(hi, 0.5);
}

TEST(BootstrapRatioInterval, IsSeededAndBracketsTheRatio) {
  const std::vector<double> a{1, 3, 2, 5, 4, 2}, b{2, 2, 4, 6, 3, 5};
  const auto first = BootstrapRatioInterval(a, b, 1000, 42);
  EXPECT_EQ(first, BootstrapRatioInterval(a, b, 1000, 42));
  EXPECT_LT(first.first, 17.0 / 22.0);
  EXPECT_GT(first.second, 17.0 / 22.0);
  EXPECT_TRUE(std::isnan(BootstrapRatioInterval({}, {}, 10, 1).first));
}

TEST(McNemarExactP, IsTheTwoSidedBinomialTail) {
  EXPECT_DOUBLE_EQ(McNemarExactP(0, 0), 1.0);
  EXPECT_DOUBLE_EQ(McNemarExactP(3, 3), 1.0);
  EXPECT_NEAR(McNemarExactP(0, 6), 2.0 / 64.0, 1e-12);
  EXPECT_NEAR(McNemarExactP(6, 0), 2.0 / 64.0, 1e-12);
  EXPECT_NEAR(McNemarExactP(1, 9), 2.0 * 11.0 / 1024.0, 1e-12);  // (C(10,0) + C(10,1)) / 2^10
  EXPECT_EQ(McNemarExactP(8, 5), 2.0 * (1 + 13 + 78 + 286 + 715 + 1287) / 8192.0);  // exact
  // Either side of the switch to log-binomials (n = 1000 and 1001), against exact big-integer
  // sums: 2 · Σ_{k ≤ 480} C(n, k) / 2^n.
  EXPECT_NEAR(McNemarExactP(480, 520), 0.21744829320414094, 1e-12);
  EXPECT_NEAR(McNemarExactP(480, 521), 0.20610731083295322, 1e-9);
  EXPECT_NEAR(McNemarExactP(500, 501), 1.0, 1e-12);  // n = 1001: the log path
  const double big = McNemarExactP(1000, 1200);      // no overflow; clearly uneven
  EXPECT_GT(big, 0.0);
  EXPECT_LT(big, 1e-4);
  EXPECT_TRUE(std::isnan(McNemarExactP(-1, 2)));
}

TEST(Median, OddEvenAndEmpty) {
  EXPECT_EQ(Median({3, 1, 2}), 2.0);
  EXPECT_EQ(Median({4, 1, 3, 2}), 2.5);
  EXPECT_TRUE(std::isnan(Median({})));
}

ResultLine Line(long long seed, const std::string& policy, const std::string& result, double cost) {
  ResultLine r;
  r.seed = seed;
  r.policy = policy;
  r.result = result;
  r.reason = result == "success" ? "" : "why";
  r.cost = cost;
  r.observations = 2;
  r.objects = 5;
  r.visible_fraction = 0.35;
  return r;
}

TEST(SummaryJson, CountsPairsAndIgnoresOrder) {
  std::vector<ResultLine> results{
      Line(1, "greedy", "success", 1.0), Line(1, "bfs", "success", 2.0),
      Line(2, "greedy", "gave_up", 3.0), Line(2, "bfs", "success", 3.0),
      Line(3, "greedy", "success", 1.0), Line(3, "bfs", "timeout", 0.0),
  };
  const std::string a = SummaryJson(results, {});
  std::reverse(results.begin(), results.end());
  EXPECT_EQ(a, SummaryJson(results, {}));
  const auto j = nlohmann::json::parse(a);
  EXPECT_EQ(j["policies"]["greedy"]["successes"], 2);
  EXPECT_EQ(j["policies"]["bfs"]["outcomes"]["timeout"], 1);
  // Seeds 1 and 2 are paired (seed 3's BFS timed out): one win, one tie.
  EXPECT_EQ(j["greedy_vs_bfs"]["paired_seeds"], 2);
  EXPECT_EQ(j["greedy_vs_bfs"]["wins"], 1);
  EXPECT_EQ(j["greedy_vs_bfs"]["ties"], 1);
  EXPECT_DOUBLE_EQ(j["greedy_vs_bfs"]["cost_ratio"].get<double>(), 4.0 / 5.0);
  // Success pairs every seed with both results (a timeout is a failure): seed 1 both, seed 2
  // BFS only, seed 3 greedy only; the cost on seeds both won is seed 1's.
  const auto& success = j["greedy_vs_bfs"]["success"];
  EXPECT_EQ(success["paired_seeds"], 3);
  EXPECT_EQ(success["both"], 1);
  EXPECT_EQ(success["greedy_only"], 1);
  EXPECT_EQ(success["bfs_only"], 1);
  EXPECT_EQ(success["neither"], 0);
  EXPECT_DOUBLE_EQ(success["mcnemar_exact_p"].get<double>(), 1.0);
  EXPECT_EQ(j["greedy_vs_bfs"]["both_succeeded"]["seeds"], 1);
  EXPECT_DOUBLE_EQ(j["greedy_vs_bfs"]["both_succeeded"]["cost_ratio"].get<double>(), 0.5);
  EXPECT_NE(SummaryMarkdown(results, {}).find("greedy only 1, BFS only 1"), std::string::npos);
  EXPECT_EQ(j["by_occlusion"]["0.3-0.4"]["greedy"]["episodes"], 3);
  EXPECT_NE(SummaryMarkdown(results, {}).find("| greedy | 3 |"), std::string::npos);
}

ResultLine Failure(long long seed, const std::string& policy, const std::string& result,
                   const std::string& reason, const std::string& kind) {
  ResultLine r = Line(seed, policy, result, 1.0);
  r.reason = reason;
  r.reason_kind = kind;
  return r;
}

TEST(DeriveReasonKind, StripsNumbersAndNamesKnownReasons) {
  EXPECT_EQ(DeriveReasonKind("success", ""), "");
  EXPECT_EQ(DeriveReasonKind("gave_up", "no_feasible_grasp: f >= Q but no grasp of plate is"),
            "no_feasible_grasp");
  EXPECT_EQ(DeriveReasonKind("budget_exhausted",
                             "budget_exhausted: 10 observations taken, f = 0.307741 < Q"),
            "budget_exhausted");
  EXPECT_EQ(DeriveReasonKind("wrong_class", "chose mug, the target is a cup"), "wrong_class");
  EXPECT_EQ(DeriveReasonKind("wrong_pose", "pose off by 0.332 cm and 123.416° modulo symmetry"),
            "rotation");
  EXPECT_EQ(DeriveReasonKind("wrong_pose", "pose off by 6.365 cm and 115.108° modulo symmetry"),
            "position_and_rotation");
  EXPECT_EQ(DeriveReasonKind("wrong_pose", "pose off by 3.000 cm and 1.000° modulo symmetry"),
            "position");
  EXPECT_EQ(DeriveReasonKind("infeasible_grasp", "the open gripper cuts table, mug_2"),
            "gripper_collision");
  EXPECT_EQ(DeriveReasonKind("infeasible_grasp",
                             "closing the gripper does not touch the target with either finger"),
            "no_finger_contact");
  EXPECT_EQ(DeriveReasonKind("error", "worker killed by signal 11 (Segmentation fault)"),
            "signal_11");
  EXPECT_EQ(DeriveReasonKind("error", "worker exited with status 1: vantage: error: seed 5"),
            "exit_status_1");
  EXPECT_EQ(DeriveReasonKind("timeout", "worker exceeded the episode timeout of 120 s"), "timeout");
  // Anything else: the text with its numbers (and poses) replaced.
  EXPECT_EQ(DeriveReasonKind("gave_up", "The move to (θ 1.571, h -0.05) failed after 3 tries"),
            "The move to (θ #, h #) failed after # tries");
}

TEST(SummaryJson, GroupsFailuresByKindWithCountsAndAnExample) {
  const std::vector<ResultLine> results{
      Failure(4, "greedy", "budget_exhausted", "budget_exhausted: 10 observations, f = 0.93 < Q",
              "budget_exhausted"),
      Failure(1, "greedy", "budget_exhausted", "budget_exhausted: 10 observations, f = 0.31 < Q",
              "budget_exhausted"),
      Failure(2, "greedy", "gave_up", "no_feasible_grasp: no grasp of plate", "no_feasible_grasp"),
      Failure(2, "bfs", "gave_up", "no_feasible_grasp: no grasp of plate", "no_feasible_grasp"),
      Failure(3, "bfs", "gave_up", "no_feasible_grasp: no grasp of saucepan", "no_feasible_grasp"),
      Failure(5, "bfs", "wrong_pose", "pose off by 0.3 cm and 123.4°", "rotation"),
      // A line from before reason_kind: derived from the text.
      Failure(6, "bfs", "wrong_pose", "pose off by 0.2 cm and 155.4° modulo symmetry", ""),
      Line(7, "greedy", "success", 1.0),
  };
  const auto j = nlohmann::json::parse(SummaryJson(results, {}));
  const auto& greedy = j["policies"]["greedy"]["failure_reasons"];
  ASSERT_EQ(greedy.size(), 2U) << greedy.dump();
  const auto& budget = greedy["budget_exhausted"];
  EXPECT_EQ(budget["count"], 2);
  EXPECT_EQ(budget["kind"], "budget_exhausted");
  EXPECT_EQ(budget["example"], "budget_exhausted: 10 observations, f = 0.31 < Q");  // seed 1
  EXPECT_EQ(budget["seeds"], nlohmann::json::parse("[1, 4]"));
  const auto& bfs = j["policies"]["bfs"]["failure_reasons"];
  ASSERT_EQ(bfs.size(), 2U) << bfs.dump();
  EXPECT_EQ(bfs["gave_up/no_feasible_grasp"]["count"], 2);
  EXPECT_EQ(bfs["wrong_pose/rotation"]["count"], 2);
  EXPECT_EQ(bfs["wrong_pose/rotation"]["seeds"], nlohmann::json::parse("[5, 6]"));
  // Across policies, most frequent first; ties in key order.
  const auto& kinds = j["failure_kinds"];
  ASSERT_EQ(kinds.size(), 3U) << kinds.dump();
  EXPECT_EQ(kinds[0]["kind"], "no_feasible_grasp");
  EXPECT_EQ(kinds[0]["count"], 3);
  EXPECT_EQ(kinds[0]["by_policy"]["greedy"], 1);
  EXPECT_EQ(kinds[0]["by_policy"]["bfs"], 2);
  EXPECT_EQ(kinds[0]["example"]["seed"], 2);
  EXPECT_EQ(kinds[0]["example"]["policy"], "bfs");
  EXPECT_EQ(kinds[1]["outcome"], "budget_exhausted");
  EXPECT_EQ(kinds[2]["kind"], "rotation");
  const std::string md = SummaryMarkdown(results, {});
  EXPECT_NE(md.find("| gave_up/no_feasible_grasp | 3 | 2 | 1 | seed 2 bfs: no_feasible_grasp: "
                    "no grasp of plate |"),
            std::string::npos)
      << md;
  EXPECT_NE(md.find("| wrong_pose/rotation | 2 | 2 | 0 |"), std::string::npos) << md;
}

TEST(SummaryJson, BreaksSuccessDownByTargetClass) {
  std::vector<ResultLine> results{Line(1, "greedy", "success", 1.0),
                                  Line(2, "greedy", "gave_up", 1.0), Line(2, "bfs", "gave_up", 1.0),
                                  Line(3, "greedy", "success", 1.0)};
  results[0].target_class = "mug";
  results[1].target_class = results[2].target_class = "plate";
  const auto j = nlohmann::json::parse(SummaryJson(results, {}));
  EXPECT_EQ(j["by_target_class"]["mug"]["greedy"]["success_rate"], 1.0);
  EXPECT_EQ(j["by_target_class"]["plate"]["bfs"]["episodes"], 1);
  EXPECT_EQ(j["by_target_class"]["plate"]["greedy"]["success_rate"], 0.0);
  EXPECT_EQ(j["by_target_class"]["unknown"]["greedy"]["episodes"], 1);
  const std::string md = SummaryMarkdown(results, {});
  EXPECT_NE(md.find("| plate | 0/1 | 0/1 |"), std::string::npos) << md;
  EXPECT_NE(md.find("| mug | – | 1/1 |"), std::string::npos) << md;
  // Without oracle_graspable in the results, no such table.
  EXPECT_EQ(md.find("could be grasped"), std::string::npos) << md;
}

TEST(SummaryJson, SeparatesScenesAnOracleCouldNotWin) {
  std::vector<ResultLine> results{Line(1, "greedy", "success", 1.0),
                                  Line(2, "greedy", "gave_up", 1.0), Line(2, "bfs", "gave_up", 1.0),
                                  Line(3, "greedy", "budget_exhausted", 1.0)};
  results[0].oracle_graspable = 1;
  results[1].oracle_graspable = results[2].oracle_graspable = 0;
  const auto j = nlohmann::json::parse(SummaryJson(results, {}));
  EXPECT_EQ(j["by_oracle_graspable"]["graspable"]["greedy"]["success_rate"], 1.0);
  EXPECT_EQ(j["by_oracle_graspable"]["ungraspable"]["bfs"]["episodes"], 1);
  EXPECT_EQ(j["by_oracle_graspable"]["ungraspable"]["greedy"]["episodes"], 1);
  EXPECT_EQ(j["by_oracle_graspable"]["unknown"]["greedy"]["episodes"], 1);
  const std::string md = SummaryMarkdown(results, {});
  EXPECT_NE(md.find("| could grasp it | – | 1/1 |"), std::string::npos) << md;
  EXPECT_NE(md.find("| could not | 0/1 | 0/1 |"), std::string::npos) << md;
  // results.jsonl keeps it, and lines without it read as unknown.
  const ResultLine back = ResultLine::FromJson(results[1].ToJsonLine());
  EXPECT_EQ(back.oracle_graspable, 0);
  EXPECT_TRUE(back.SameResult(results[1]));
  EXPECT_EQ(results[3].ToJsonLine().find("oracle_graspable"), std::string::npos);
  EXPECT_EQ(ResultLine::FromJson(results[3].ToJsonLine()).oracle_graspable, -1);
}

}  // namespace
}  // namespace vantage::sim
