// The paper's breadth-first baseline (section VI-B): every view in breadth-first order of the
// minimum base/torso steps from the start, until the termination rule fires.
#include "planner/decision/actions.h"
#include "planner/decision/policy.h"

namespace vantage::planner {
namespace {

class BfsPolicy final : public Policy {
 public:
  std::string name() const override { return "bfs"; }
  bool NeedsGains() const override { return false; }
  PolicyChoice Choose(const PolicyContext& context) override {
    PolicyChoice choice;
    const std::vector<int> order = BreadthFirstOrder(context.params.grid, context.start);
    for (int grid_index : order) {
      for (size_t k = 0; k < context.candidates.size(); ++k) {
        if (context.candidates[k] == grid_index) {
          choice.candidate = static_cast<int>(k);
          choice.reason = "next view in breadth-first order";
          return choice;
        }
      }
    }
    choice.reason = "every view in breadth-first order was visited";
    return choice;
  }
};

}  // namespace

std::unique_ptr<Policy> MakeBfsPolicy() { return std::make_unique<BfsPolicy>(); }

}  // namespace vantage::planner
