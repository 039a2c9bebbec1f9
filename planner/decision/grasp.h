#pragma once
/// @file
/// Grasp selection for a hypothesis: its class's grasps X_WG = X_WO · X_OG, each checked for
/// reach and collision. The PR2 gripper is approximated in G (see object_database.h: +x the
/// approach, ±y the closing direction) by three boxes: two fingers at y = ±(opening/2 + 7.5 mm),
/// 15 × 20 mm in y × z, spanning x ∈ [−45, +5] mm, and the palm, x ∈ [−130, −45] mm,
/// y ± 50 mm, z ± 30 mm. A grasp is feasible when
///  - X_WG's origin height is within [reach_z_min_m, reach_z_max_m] (the arm's band),
///  - the approach's z component is at most max_approach_up (no grasps from under the table),
///  - every box corner is at least table_clearance_m above the table plane,
///  - at most obstacle_max_points observed obstacle points lie inside the boxes, and no box
///    sample point (corners, face centres, centre) lies inside an obstacle primitive.

#include <Eigen/Geometry>
#include <string>
#include <vector>

#include "planner/core/hypothesis.h"
#include "planner/core/observation.h"
#include "planner/decision/params.h"
#include "planner/objects/object_database.h"

namespace vantage::planner {

struct GraspCandidate {
  int grasp_index = -1;  ///< into ObjectClass::grasps
  std::string name;
  Eigen::Isometry3d X_WG = Eigen::Isometry3d::Identity();
  bool feasible = false;
  std::string reason;  ///< why not feasible: "reach", "approach", "table", "obstacle_points",
                       ///< "obstacle_primitive"; "" when feasible
};

/// Every grasp of `object_class` placed at `hypothesis.X_WO`, in the class's order, checked.
std::vector<GraspCandidate> EvaluateGrasps(const Hypothesis& hypothesis,
                                           const ObjectClass& object_class,
                                           const Observation& observation,
                                           const GraspParams& params);

/// Whether two gripper poses are the same grasp within the grasp-share tolerances.
bool SameGrasp(const Eigen::Isometry3d& X_WG_a, const Eigen::Isometry3d& X_WG_b,
               const GraspParams& params);

}  // namespace vantage::planner
