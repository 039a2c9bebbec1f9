#include "planner/decision/prior_witnesses.h"

#include <algorithm>

#include "common/point_grid.h"
#include "planner/decision/prediction.h"

namespace vantage::planner {

std::vector<Eigen::Vector3d> UnexplainedPredictedPoints(const Hypothesis& hypothesis,
                                                        const Observation& observation,
                                                        const BeliefParams& params) {
  const HypothesisGeometry geometry = MakeHypothesisGeometry(hypothesis, params);
  const PrimitiveSet primitives(observation.primitives);
  const std::vector<std::uint8_t> visible = PredictVisible(
      hypothesis, geometry, observation.sensor_origin_W, primitives, params, nullptr);
  std::vector<Eigen::Vector3d> explaining = observation.target_W;
  explaining.insert(explaining.end(), observation.obstacle_W.begin(), observation.obstacle_W.end());
  if (params.table_explains) {
    explaining.insert(explaining.end(), observation.table_W.begin(), observation.table_W.end());
  }
  const common::PointGrid grid(std::move(explaining),
                               std::max(params.visibility_radius_m / 1.5, 1e-3),
                               common::kManyQueries);
  std::vector<Eigen::Vector3d> out;
  for (size_t i = 0; i < visible.size(); ++i) {
    if (visible[i] && !grid.AnyWithin(hypothesis.cloud_W[i], params.visibility_radius_m)) {
      out.push_back(hypothesis.cloud_W[i]);
    }
  }
  return out;
}

std::vector<Eigen::Vector3d> UnexplainedTargetPoints(const Hypothesis& hypothesis,
                                                     const Observation& observation,
                                                     const BeliefParams& params) {
  const HypothesisGeometry geometry = MakeHypothesisGeometry(hypothesis, params);
  std::vector<Eigen::Vector3d> out;
  for (const auto& o : observation.target_W) {
    if (o.allFinite() && !geometry.grid.AnyWithin(o, params.visibility_radius_m)) out.push_back(o);
  }
  return out;
}

}  // namespace vantage::planner
