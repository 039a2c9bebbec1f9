#include "planner/decision/policy.h"

namespace vantage::planner {

std::unique_ptr<Policy> MakePolicy(std::string_view name) {
  if (name == "greedy") return MakeGreedyPolicy();
  if (name == "bfs") return MakeBfsPolicy();
  if (name == "random") return MakeRandomPolicy();
  return nullptr;
}

std::vector<std::string> PolicyNames() { return {"greedy", "bfs", "random"}; }

}  // namespace vantage::planner
