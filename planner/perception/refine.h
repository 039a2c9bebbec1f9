#pragma once
/// @file
/// Local refinement of one hypothesis' pose against the target points of every observation so
/// far (ICP in x, y, yaw; no feature search). Hypotheses are a discrete set — a body of
/// revolution's symmetric poses are 360°/j apart, 45° at the default j = 8 — so the most
/// probable one can be the right class and roughly the right pose yet off by up to half that
/// spacing. The recognizer refines it once, before grasping.

#include <string>
#include <vector>

#include "planner/core/hypothesis.h"
#include "planner/core/observation.h"
#include "planner/objects/object_database.h"
#include "planner/perception/params.h"
#include "planner/perception/perception.h"

namespace vantage::planner {

struct RefinedHypothesis {
  bool refined = false;  ///< false: `hypothesis` is the input, unchanged (see `reason`)
  Hypothesis hypothesis;
  double fitness_before_m = 0.0;  ///< e of the input pose on the observation's target
  double fitness_after_m = 0.0;   ///< e of the refined pose (== before when not refined)
  double moved_m = 0.0;           ///< translation between the two poses
  double turned_rad = 0.0;        ///< |yaw| between the two poses
  std::string reason;             ///< why not refined
};

/// Refines `h` against `observation.target_W` (in W, e.g. the union of every scan's target
/// points) on the table `observation.table_plane_W`. The refinement is kept only when it
/// lowers the fitness and moves at most `max_move_m` and turns at most `max_turn_rad` (a larger
/// jump would be another hypothesis, not this one refined). `prepared` must be
/// PrepareDatabase(classes, params).
RefinedHypothesis RefineHypothesis(const Hypothesis& h, const Observation& observation,
                                   const std::vector<ObjectClass>& classes,
                                   const PreparedDatabase& prepared, const PerceptionParams& params,
                                   double max_move_m, double max_turn_rad);

}  // namespace vantage::planner
