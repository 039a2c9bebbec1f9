#include "planner/decision/perception_functions.h"

namespace vantage::planner {

PerceptionFunctions MakePerceptionFunctions(const std::vector<ObjectClass>& classes,
                                            const PreparedDatabase& prepared,
                                            const PerceptionParams& params) {
  PerceptionFunctions f;
  f.segment = [&params](const Scan& scan, const Eigen::Vector3d& hint_W) {
    return Segment(scan, hint_W, params);
  };
  f.hypothesize = [&classes, &prepared, &params](const Observation& observation) {
    return GenerateHypotheses(observation, classes, prepared, params);
  };
  return f;
}

}  // namespace vantage::planner
