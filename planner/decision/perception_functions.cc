#include "planner/decision/perception_functions.h"

#include "planner/perception/refine.h"
#include "planner/perception/track.h"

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
  f.refine = [&classes, &prepared, &params](const Hypothesis& h, const Observation& observation,
                                            double max_move_m, double max_turn_rad) {
    return RefineHypothesis(h, observation, classes, prepared, params, max_move_m, max_turn_rad);
  };
  f.track = [&classes, &prepared, &params](
                const std::vector<Hypothesis>& belief, const std::vector<int>& which,
                const std::vector<Eigen::Isometry3d>& born_W, const Observation& observation,
                double max_move_m, double max_turn_rad) {
    return TrackHypotheses(belief, which, born_W, observation, classes, prepared, params,
                           max_move_m, max_turn_rad);
  };
  return f;
}

PerceptionFunctions MakePerceptionFunctions(const ObjectDatabase& database,
                                            PreparationCache& preparations,
                                            const PerceptionParams& params,
                                            const std::vector<int>* oracle_labels) {
  PerceptionFunctions f;
  f.segment = [params, oracle_labels](const Scan& scan, const Eigen::Vector3d& hint_W) {
    return oracle_labels != nullptr ? SegmentWithLabels(scan, *oracle_labels, params)
                                    : Segment(scan, hint_W, params);
  };
  f.hypothesize = [&database, &preparations, params](const Observation& observation) {
    return GenerateHypotheses(observation, database, preparations.Get(database, params), params);
  };
  f.refine = [&database, &preparations, params](const Hypothesis& h, const Observation& observation,
                                                double max_move_m, double max_turn_rad) {
    return RefineHypothesis(h, observation, database.classes(), preparations.Get(database, params),
                            params, max_move_m, max_turn_rad);
  };
  f.track = [&database, &preparations, params](
                const std::vector<Hypothesis>& belief, const std::vector<int>& which,
                const std::vector<Eigen::Isometry3d>& born_W, const Observation& observation,
                double max_move_m, double max_turn_rad) {
    return TrackHypotheses(belief, which, born_W, observation, database.classes(),
                           preparations.Get(database, params), params, max_move_m, max_turn_rad);
  };
  return f;
}

}  // namespace vantage::planner
