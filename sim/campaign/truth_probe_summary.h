#pragma once
/// @file
/// The truth probe across a campaign (sim/episode/truth_probe.h): each result line carries its
/// episode's probe totals, and the summary aggregates them per policy: how often each prior
/// vetoes the true hypothesis, per view and per episode, the distribution of the truth's fitness
/// weight, and how often the truth was generated and is in the belief at the end.

#include <nlohmann/json.hpp>
#include <optional>
#include <string>
#include <vector>

namespace vantage::sim {

/// The priors of the belief update, in the order the totals count them.
inline constexpr const char* kTruthProbePriors[] = {"collision", "visibility", "free_space",
                                                    "shape"};

/// One episode's probe totals (episode.json "truth_probe").
struct TruthProbeTotals {
  int views = 0;                        ///< views at which the truth was weighed
  int vetoes[4] = {0, 0, 0, 0};         ///< views each prior (kTruthProbePriors) vetoed it
  int any_veto = 0;                     ///< views at which at least one prior vetoed it
  std::vector<double> fitness_weights;  ///< per weighed view, in step order
  bool generated = false;               ///< some belief member ever lay within the tolerances
  int final_rank = 0;  ///< rank of the truth's best living member at the end (0: none)

  nlohmann::ordered_json ToJson() const;
  /// From episode.json's "truth_probe" or a result line's; nullopt for a missing or null one.
  /// @throws nlohmann::json::exception for a malformed one.
  static std::optional<TruthProbeTotals> FromJson(const nlohmann::json& j);
  bool operator==(const TruthProbeTotals& o) const;
};

/// summary.json's "truth_probe" for the episodes of `policy` that carry totals (`totals`
/// holds them, one per such episode): per prior views and episodes vetoed and their rates, any
/// prior, the fitness weight's median, quartiles and share ≥ 0.9, truth generated and final
/// rank shares. Null when no episode carries totals.
nlohmann::ordered_json TruthProbeAggregate(const std::vector<const TruthProbeTotals*>& totals);

/// summary.md's rows (one per policy) of the probe table, with its header when `header`.
std::string TruthProbeMarkdownRow(const std::string& policy, const nlohmann::ordered_json& agg);
std::string TruthProbeMarkdownHeader();

}  // namespace vantage::sim
