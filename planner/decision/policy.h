#pragma once
/// @file
/// Action-selection policies behind one interface. A policy sees the candidate views (feasible
/// and not yet visited), their expected gains Δ_f when it asked for them, and a seeded generator,
/// and picks one or none. A new policy is one file: implement Policy, construct it and hand it to
/// the Recognizer; to make it selectable by name, add a line to MakePolicy (policy.cc).

#include <memory>
#include <random>
#include <string>
#include <string_view>
#include <vector>

#include "planner/core/scan.h"
#include "planner/decision/params.h"
#include "planner/decision/utility.h"

namespace vantage::planner {

struct PolicyContext {
  const std::vector<ViewPose>& grid;     ///< every action, MakeActionGrid(params.grid, start)
  const std::vector<int>& candidates;    ///< indices into grid: feasible, not yet visited
  const std::vector<ActionGain>& gains;  ///< per candidate (same order), with cost; or empty
  const std::vector<ViewPose>& visited;  ///< views observed so far, in order
  ViewPose start;                        ///< the first view
  ViewPose current;                      ///< the view of the latest scan
  const DecisionParams& params;
  std::mt19937_64& rng;  ///< seeded from params.seed by the Recognizer
};

struct PolicyChoice {
  int candidate = -1;  ///< index into PolicyContext::candidates; −1: nothing worth doing
  std::string reason;  ///< why, for the record
};

class Policy {
 public:
  virtual ~Policy() = default;
  virtual std::string name() const = 0;
  /// Whether Choose reads PolicyContext::gains (the Recognizer computes them only then, unless
  /// params.record_gains_for_all_policies).
  virtual bool NeedsGains() const = 0;
  virtual PolicyChoice Choose(const PolicyContext& context) = 0;
};

/// The paper's adaptive greedy: argmax Δ_f(a)/c(a) over candidates with Δ_f > min_gain (ties:
/// the lower candidate index); none → −1.
std::unique_ptr<Policy> MakeGreedyPolicy();
/// The paper's baseline: the first candidate in BreadthFirstOrder(params.grid, start).
std::unique_ptr<Policy> MakeBfsPolicy();
/// A uniformly random candidate (rng() mod n, the same on every platform).
std::unique_ptr<Policy> MakeRandomPolicy();

/// "greedy", "bfs" or "random"; nullptr for any other name.
std::unique_ptr<Policy> MakePolicy(std::string_view name);
/// The names MakePolicy knows, in that order.
std::vector<std::string> PolicyNames();

}  // namespace vantage::planner
