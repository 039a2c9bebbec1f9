#pragma once
/// @file
/// Scoring a grasp in the Bullet world: the PR2 gripper at X_WG, opened, must not cut the table
/// or any object (the target included), and closing it must bring both fingers into contact
/// with the target. Ground truth only: the planner never sees this.

#include <Eigen/Geometry>
#include <memory>
#include <string>
#include <vector>

#include "planner/decision/params.h"
#include "planner/objects/object_database.h"
#include "sim/core/world_geometry.h"
#include "sim/robot/pr2.h"

namespace vantage::sim {

struct GraspCheckParams {
  double penetration_tolerance_m = 0.001;  ///< deeper than this counts as a collision
  double contact_distance_m = 0.0005;      ///< a finger within this of the target touches it
  double closing_step_m = 0.002;           ///< finger gap step while closing
};

struct GraspCheck {
  bool feasible = false;
  std::string reason;                   ///< why not; "" when feasible
  std::vector<std::string> collisions;  ///< bodies the open gripper cuts ("table", objects)
  bool left_finger_contact = false;
  bool right_finger_contact = false;
  double contact_opening_m = -1.0;  ///< gap at which the second finger touched (−1: never)
};

/// Checks grasps against the static bodies (table and objects) of one world state.
class GraspChecker {
 public:
  /// Copies the floor, table and object bodies of `geometry` (robot bodies are ignored).
  GraspChecker(const WorldGeometry& geometry, const Pr2Model& pr2, GraspCheckParams params = {});
  ~GraspChecker();
  GraspChecker(const GraspChecker&) = delete;
  GraspChecker& operator=(const GraspChecker&) = delete;

  /// The gripper with tool frame at X_WG, opened to `opening_m`, closing on `target_name`.
  /// @throws std::invalid_argument when the opening is outside the gripper's range or the
  ///         target is not a body of the geometry.
  GraspCheck Check(const Eigen::Isometry3d& X_WG, double opening_m,
                   const std::string& target_name) const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

/// Ground truth for "could this target be grasped at all": the grasps of `object_class` at the
/// object's true pose X_WO that the planner's own grasp filter would pass there (reach band,
/// approach, clearance above the table plane z = table_top_z_m: planner::EvaluateGrasps with
/// `filter`, no obstacle points) and that `checker` then finds feasible, by name in the class's
/// order, at most `max_count` of them (0: all; each Bullet check costs ~15 ms). What a policy
/// that knew the pose could take; empty for a pan resting upside down, a plate flat on the
/// table, or a target boxed in by clutter.
std::vector<std::string> FeasibleTrueGrasps(const GraspChecker& checker,
                                            const planner::ObjectClass& object_class,
                                            const Eigen::Isometry3d& X_WO,
                                            const std::string& target_name, double table_top_z_m,
                                            const planner::GraspParams& filter, int max_count = 0);

}  // namespace vantage::sim
