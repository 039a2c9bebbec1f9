#include "sim/campaign/summary.h"
#include "sim/campaign/truth_probe_summary.h"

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

// Hand-made records: recognized counts whether or not a grasp existed; success needs both.
TEST(SummaryJson, ReportsRecognizedAndSuccessPerPolicyAndPaired) {
  std::vector<ResultLine> results;
  auto add = [&](long long seed, const std::string& policy, const std::string& result,
                 int recognized) {
    ResultLine r = Line(seed, policy, result, 2.0);
    r.recognized = recognized;
    r.success = recognized == 1 && result == "success" ? 1 : 0;
    results.push_back(r);
  };
  // greedy: recognized 3 of 4 (one gave up for want of a grasp), success 2.
  add(0, "greedy", "success", 1);
  add(1, "greedy", "success", 1);
  add(2, "greedy", "gave_up", 1);
  add(3, "greedy", "wrong_pose", 0);
  // bfs: recognized 1 of 4.
  add(0, "bfs", "success", 1);
  add(1, "bfs", "budget_exhausted", 0);
  add(2, "bfs", "gave_up", 0);
  add(3, "bfs", "wrong_class", 0);
  const auto j = nlohmann::json::parse(SummaryJson(results, {}));
  const auto& greedy = j["policies"]["greedy"];
  EXPECT_EQ(greedy["successes"], 2);
  EXPECT_EQ(greedy["recognized"], 3);
  EXPECT_EQ(greedy["recognized_episodes"], 4);
  EXPECT_DOUBLE_EQ(greedy["recognized_rate"].get<double>(), 0.75);
  const auto [lo, hi] = WilsonInterval(3, 4);
  EXPECT_DOUBLE_EQ(greedy["recognized_rate_wilson95"][0].get<double>(), lo);
  EXPECT_DOUBLE_EQ(greedy["recognized_rate_wilson95"][1].get<double>(), hi);
  EXPECT_DOUBLE_EQ(j["policies"]["bfs"]["recognized_rate"].get<double>(), 0.25);
  const auto& rec = j["greedy_vs_bfs"]["recognized"];
  EXPECT_EQ(rec["both"], 1);
  EXPECT_EQ(rec["greedy_only"], 2);
  EXPECT_EQ(rec["bfs_only"], 0);
  EXPECT_EQ(rec["neither"], 1);
  EXPECT_DOUBLE_EQ(rec["mcnemar_exact_p"].get<double>(), McNemarExactP(2, 0));
  EXPECT_EQ(j["greedy_vs_bfs"]["success"]["greedy_only"], 1);
  const std::string md = SummaryMarkdown(results, {});
  EXPECT_NE(md.find("| greedy | 4 | 0.500 | ["), std::string::npos) << md;
  EXPECT_NE(md.find("Recognized on 4 paired seeds: both 1, greedy only 2"), std::string::npos)
      << md;
  // A recorded success of 0 wins over the outcome's name (the two agree in real episodes).
  results[0].success = 0;
  EXPECT_EQ(nlohmann::json::parse(SummaryJson(results, {}))["policies"]["greedy"]["successes"], 1);
}

TEST(SummaryJson, OlderResultsWithoutTheMetricsStillLoad) {
  // A version-1 line: no schema, recognized, success or draws.
  const ResultLine old = ResultLine::FromJson(
      R"({"seed":4,"policy":"greedy","result":"success","reason":"","observations":2,)"
      R"("cost":3.5,"objects":5,"visible_fraction":0.4,"wall_s":1.0})");
  EXPECT_EQ(old.recognized, -1);
  EXPECT_EQ(old.success, -1);
  EXPECT_TRUE(old.Success());
  EXPECT_EQ(old.scene_draws, -1);
  ResultLine failed = old;
  failed.seed = 5;
  failed.result = "gave_up";
  EXPECT_FALSE(failed.Success());
  const auto j = nlohmann::json::parse(SummaryJson({old, failed}, {}));
  EXPECT_EQ(j["policies"]["greedy"]["successes"], 1);
  EXPECT_EQ(j["policies"]["greedy"]["recognized_episodes"], 0);
  EXPECT_TRUE(j["policies"]["greedy"]["recognized_rate"].is_null());
  EXPECT_FALSE(j.contains("scene_generation"));
  EXPECT_NE(SummaryMarkdown({old, failed}, {}).find("| – | – |"), std::string::npos);
  // A version-2 line round-trips every new field; an unknown schema is refused.
  ResultLine v2 = old;
  v2.recognized = 1;
  v2.success = 0;
  v2.scene_draws = 3;
  v2.scene_start_views = 17;
  v2.scene = "paper_scene_2";
  const std::string text = v2.ToJsonLine();
  EXPECT_EQ(text.rfind(R"({"schema":"vantage.result/3",)", 0), 0U) << text;
  const ResultLine back = ResultLine::FromJson(text);
  EXPECT_TRUE(back.SameResult(v2));
  EXPECT_EQ(back.scene, "paper_scene_2");
  EXPECT_FALSE(back.SameResult(old));
  EXPECT_THROW(ResultLine::FromJson(R"({"schema":"vantage.result/9","seed":1,"policy":"greedy",)"
                                    R"("result":"success"})"),
               std::runtime_error);
  // Version 2 lines (before the truth probe) still read, without a probe.
  const ResultLine v2_line = ResultLine::FromJson(
      R"({"schema":"vantage.result/2","seed":1,"policy":"greedy","result":"success"})");
  EXPECT_FALSE(v2_line.truth_probe.has_value());
  // Version 3: the truth probe's totals round-trip and take part in the comparison.
  ResultLine v3 = v2;
  TruthProbeTotals probe;
  probe.views = 3;
  probe.vetoes[2] = 1;
  probe.any_veto = 1;
  probe.fitness_weights = {0.5, 0.9, 0.95};
  probe.generated = true;
  probe.final_rank = 2;
  v3.truth_probe = probe;
  const ResultLine v3_back = ResultLine::FromJson(v3.ToJsonLine());
  ASSERT_TRUE(v3_back.truth_probe.has_value());
  EXPECT_TRUE(*v3_back.truth_probe == probe);
  EXPECT_TRUE(v3_back.SameResult(v3));
  EXPECT_FALSE(v3_back.SameResult(v2));
}

TEST(SummaryJson, ReportsTheSceneGeneratorsDrawsOncePerSeed) {
  std::vector<ResultLine> results;
  for (long long seed = 0; seed < 4; ++seed) {
    for (const char* policy : {"greedy", "bfs"}) {
      ResultLine r = Line(seed, policy, "success", 1.0);
      r.scene_draws = seed == 3 ? 2 : 1;
      r.scene_start_views = seed == 3 ? 9 : 1 + static_cast<int>(seed);
      results.push_back(r);
    }
  }
  const auto j = nlohmann::json::parse(SummaryJson(results, {}));
  const auto& g = j["scene_generation"];
  EXPECT_EQ(g["seeds"], 4);
  EXPECT_DOUBLE_EQ(g["draws_mean"].get<double>(), 1.25);
  EXPECT_EQ(g["draws_max"], 2);
  EXPECT_EQ(g["draws_histogram"]["1"], 3);
  EXPECT_EQ(g["draws_histogram"]["2"], 1);
  EXPECT_DOUBLE_EQ(g["start_views_mean"].get<double>(), 15.0 / 4.0);
  EXPECT_EQ(g["start_views_max"], 9);
  EXPECT_NE(SummaryMarkdown(results, {}).find("seeds by draws: 1: 3; 2: 1."), std::string::npos);
}

}  // namespace
}  // namespace vantage::sim
