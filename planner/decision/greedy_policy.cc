// The paper's adaptive greedy policy (section IV-B, Algorithm 1 line 35).
#include <algorithm>
#include <cmath>
#include <limits>

#include "planner/core/pose.h"
#include "planner/decision/actions.h"

#include "planner/decision/policy.h"

namespace vantage::planner {
namespace {

class GreedyPolicy final : public Policy {
 public:
  std::string name() const override { return "greedy"; }
  bool NeedsGains() const override { return true; }
  PolicyChoice Choose(const PolicyContext& context) override {
    PolicyChoice choice;
    double best = 0.0;
    for (size_t k = 0; k < context.gains.size() && k < context.candidates.size(); ++k) {
      const ActionGain& g = context.gains[k];
      if (!(g.gain > context.params.min_gain) || !(g.cost > 0.0)) continue;
      const double ratio = g.gain / g.cost;
      if (choice.candidate < 0 || ratio > best) {
        best = ratio;
        choice.candidate = static_cast<int>(k);
      }
    }
    if (choice.candidate >= 0) {
      choice.reason = "max expected gain per cost";
      return choice;
    }
    choice.reason = "no action has a positive expected gain";
    if (context.params.zero_gain_fallback != ZeroGainFallback::kExplore) return choice;
    // Every Δ_f is 0: the view farthest in base angle from every observed one, per unit cost.
    best = -1.0;
    for (size_t k = 0; k < context.candidates.size(); ++k) {
      const ViewPose& v = context.grid[context.candidates[k]];
      double novelty = std::numeric_limits<double>::infinity();
      for (const ViewPose& seen : context.visited) {
        novelty =
            std::min(novelty, std::abs(AngleDifference(v.base_angle_rad, seen.base_angle_rad)));
      }
      if (context.visited.empty()) novelty = 0.0;
      const double cost = ActionCost(context.current, v, context.params.cost);
      const double score = cost > 0.0 ? novelty / cost : 0.0;
      if (score > best) {
        best = score;
        choice.candidate = static_cast<int>(k);
      }
    }
    if (choice.candidate >= 0) {
      choice.reason =
          "no action has a positive expected gain: the view farthest in base angle from every "
          "observed one per cost (zero_gain_fallback: explore)";
    }
    return choice;
  }
};

}  // namespace

std::unique_ptr<Policy> MakeGreedyPolicy() { return std::make_unique<GreedyPolicy>(); }

}  // namespace vantage::planner
