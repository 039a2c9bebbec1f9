#pragma once
/// @file
/// Hypotheses that follow the evidence (paper Algorithm 1, lines 7–8): at every later step
/// each living hypothesis is refined by the 3-DoF ICP of registration (x, y, yaw on the table,
/// RefinePlanar) from its current pose against the target points accumulated over every scan so
/// far, and its template, normals, grasps and symmetry sector move with it. The world frame is
/// fixed and the objects do not move, so the motion update is the identity; what changes is
/// how much of the target has been seen (a fragment becomes the whole object, a handle shows).
/// A refinement is kept only when it lowers the registration fitness and the pose stays within
/// max_move_m and max_turn_rad of where the hypothesis was born (a larger jump would be another
/// hypothesis). Deterministic: ICP has no random choice, and each hypothesis is refined alone.

#include <vector>

#include "planner/core/hypothesis.h"
#include "planner/core/observation.h"
#include "planner/objects/object_database.h"
#include "planner/perception/params.h"
#include "planner/perception/perception.h"

namespace vantage::planner {

/// What tracking did to one hypothesis.
struct TrackedPose {
  bool moved = false;
  Eigen::Isometry3d X_WO = Eigen::Isometry3d::Identity();  ///< the new pose (moved only)
  double fitness_before_m = 0.0;
  double fitness_after_m = 0.0;
  double moved_m = 0.0;     ///< from the pose before this refinement
  double turned_rad = 0.0;  ///< |yaw| from the pose before this refinement
};

/// Refines `belief[i]` for every i in `which` against `observation.target_W` (the accumulated
/// target points) on `observation.table_plane_W`. `born_W[i]` is the pose hypothesis i was born
/// at (the bounds are measured from it). One TrackedPose per entry of `which`, in order.
/// `prepared` must be PrepareDatabase(classes, params).
std::vector<TrackedPose> TrackHypotheses(
    const std::vector<Hypothesis>& belief, const std::vector<int>& which,
    const std::vector<Eigen::Isometry3d>& born_W, const Observation& observation,
    const std::vector<ObjectClass>& classes, const PreparedDatabase& prepared,
    const PerceptionParams& params, double max_move_m, double max_turn_rad);

/// `h` moved rigidly to X_WO (template, normals, grasps and symmetry sector with it).
void MoveHypothesis(Hypothesis& h, const Eigen::Isometry3d& X_WO);

}  // namespace vantage::planner
