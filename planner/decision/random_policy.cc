// A seeded uniformly random view: the floor any informed policy should beat.
#include "planner/decision/policy.h"

namespace vantage::planner {
namespace {

class RandomPolicy final : public Policy {
 public:
  std::string name() const override { return "random"; }
  bool NeedsGains() const override { return false; }
  PolicyChoice Choose(const PolicyContext& context) override {
    PolicyChoice choice;
    if (context.candidates.empty()) {
      choice.reason = "no candidate view";
      return choice;
    }
    choice.candidate = static_cast<int>(context.rng() % context.candidates.size());
    choice.reason = "uniformly random view";
    return choice;
  }
};

}  // namespace

std::unique_ptr<Policy> MakeRandomPolicy() { return std::make_unique<RandomPolicy>(); }

}  // namespace vantage::planner
