// The paper's adaptive greedy policy (section IV-B, Algorithm 1 line 35).
#include <cmath>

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
    choice.reason = choice.candidate >= 0 ? "max expected gain per cost"
                                          : "no action has a positive expected gain";
    return choice;
  }
};

}  // namespace

std::unique_ptr<Policy> MakeGreedyPolicy() { return std::make_unique<GreedyPolicy>(); }

}  // namespace vantage::planner
