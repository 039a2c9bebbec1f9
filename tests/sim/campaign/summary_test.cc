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
  EXPECT_EQ(j["by_occlusion"]["0.3-0.4"]["greedy"]["episodes"], 3);
  EXPECT_NE(SummaryMarkdown(results, {}).find("| greedy | 3 |"), std::string::npos);
}

}  // namespace
}  // namespace vantage::sim
