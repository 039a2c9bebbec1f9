#pragma once
/// @file
/// View poses as actions: where the laser is for a view, the action grid, the cost of a move
/// (paper eq. 10) and the breadth-first order of the paper's baseline.

#include <Eigen/Core>
#include <vector>

#include "planner/core/scan.h"
#include "planner/decision/params.h"

namespace vantage::planner {

/// The laser origin (laser_tilt_link) in W for `view`, per the documented rig geometry.
Eigen::Vector3d SensorOrigin(const ViewPose& view, const SensorRigParams& rig);

/// The base centre in W (at floor height, z = 0) for `view`.
Eigen::Vector3d BaseOrigin(const ViewPose& view, const SensorRigParams& rig);

/// The grid of candidate views around `start`: base angles start + k·step (k = −n..n, wrapped to
/// [−π, π)) × the torso levels, ordered base-major (k ascending, then torso level as given).
/// Levels outside [torso_min_m, torso_max_m] or non-finite are left out, so the grid may be empty.
std::vector<ViewPose> MakeActionGrid(const ActionGridParams& grid, const ViewPose& start);

/// c(a) = c_θ|Δθ| + c_h|Δh| + c_0 for moving from `from` to `to`; Δθ is the shortest rotation.
double ActionCost(const ViewPose& from, const ViewPose& to, const CostParams& cost);

/// The terms of c(a) for a move: c_θ|Δθ|, c_h|Δh|, c_0, and ActionCost's total.
struct MoveCost {
  double theta = 0.0;
  double h = 0.0;
  double c0 = 0.0;
  double total = 0.0;
};
MoveCost CostOfMove(const ViewPose& from, const ViewPose& to, const CostParams& cost);

/// The paper's BFS baseline order: every grid view in breadth-first order of the number of
/// minimum moves (one base step or one torso level) from `start`'s grid node; ties in the order
/// the neighbours are expanded: base +1, base −1, torso +1, torso −1. The start's own node comes
/// first when the start lies on the grid. Indices refer to MakeActionGrid(grid, start).
std::vector<int> BreadthFirstOrder(const ActionGridParams& grid, const ViewPose& start);

/// Same two views up to 1e-9 rad (wrapped) and 1e-9 m.
bool SameView(const ViewPose& a, const ViewPose& b);

}  // namespace vantage::planner
