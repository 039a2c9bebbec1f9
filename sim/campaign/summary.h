#pragma once
/// @file
/// The numbers a researcher publishes from a campaign: per-policy success rates with Wilson
/// intervals, cost and observation statistics, failure reasons, the paired greedy-vs-BFS
/// comparison on the same seeds, throughput, and breakdowns by occlusion and object count.

#include <cstdint>
#include <string>
#include <utility>
#include <vector>

#include "sim/campaign/results.h"

namespace vantage::sim {

/// Wilson score interval for `successes` out of `trials` at confidence z (1.96 → 95 %).
/// Returns (0, 1) for zero trials.
std::pair<double, double> WilsonInterval(int successes, int trials, double z = 1.96);

/// Percentile bootstrap interval of Σ a_i / Σ b_i over pairs (a_i, b_i), resampling pairs with
/// replacement `resamples` times from a generator seeded with `seed`. (NaN, NaN) when empty.
std::pair<double, double> BootstrapRatioInterval(const std::vector<double>& a,
                                                 const std::vector<double>& b, int resamples,
                                                 std::uint64_t seed, double confidence = 0.95);

/// Two-sided exact McNemar test for paired successes: `b` seeds only the first policy won, `c`
/// only the second. 2 · P(X ≤ min(b, c)), X ~ Binomial(b + c, 1/2), at most 1; 1 when b + c = 0.
double McNemarExactP(int b, int c);

/// The failure kind summaries group by: "outcome/reason_kind" (e.g. "gave_up/no_feasible_grasp"),
/// the outcome alone when the kind is empty or repeats it ("budget_exhausted"); a line without
/// reason_kind gets DeriveReasonKind's.
std::string FailureKindKey(const ResultLine& r);

/// Median of a copy of `values` (mean of the middle two for an even count); NaN when empty.
double Median(std::vector<double> values);

struct SummaryOptions {
  double wall_hours = 0.0;  ///< campaign wall time, for throughput (0: not reported)
  int timed_episodes = -1;  ///< episodes run in that wall time (-1: all results; a resumed run
                            ///< ran fewer than it holds)
  int jobs = 1;
  double episode_wall_s = 0.0;  ///< Σ of those episodes' worker wall times (0: not reported)
  double episode_cpu_s = 0.0;   ///< Σ of their worker CPU times (0: not reported)
  /// Merged shards: how many were timed, and Σ of their own rates (episodes/hour the shards
  /// achieve together when they run at the same time). 0: a single campaign directory.
  int shards = 0;
  double aggregate_episodes_per_hour = 0.0;
  /// Environmental failures left out of the numbers (NeedsRedo: redone by --resume); written as
  /// summary.json's `to_redo` and a line of summary.md when not 0.
  int to_redo = 0;
  std::uint64_t bootstrap_seed = 1;
  int bootstrap_resamples = 2000;
};

/// summary.json: results are sorted by (seed, policy) first, so the output depends on the set of
/// results only, never on the order workers finished in.
std::string SummaryJson(std::vector<ResultLine> results, const SummaryOptions& options);
/// summary.md: the same numbers as tables.
std::string SummaryMarkdown(std::vector<ResultLine> results, const SummaryOptions& options);

}  // namespace vantage::sim
