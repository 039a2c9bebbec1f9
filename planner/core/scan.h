#pragma once
/// @file
/// The data that crosses the sim → planner seam: a view pose and the laser scan taken from it.
/// Nothing here carries ground truth; the sim keeps its labels to itself.

#include <Eigen/Core>
#include <vector>

namespace vantage::planner {

/// Where the robot stands: base angle θ around the table centre (the base faces the centre)
/// and torso lift height h above its lowest position.
struct ViewPose {
  double base_angle_rad = 0.0;
  double torso_m = 0.0;

  bool operator==(const ViewPose&) const = default;
};

/// One sweep of the tilting laser, in the world frame W.
/// Invariant: `p_W.size() == origin_W.size()`; point i was measured along the ray from
/// `origin_W[i]` to `p_W[i]`.
struct Scan {
  std::vector<Eigen::Vector3d> p_W;       ///< measured points, m, in W
  std::vector<Eigen::Vector3d> origin_W;  ///< the sensor origin of each point, m, in W
  ViewPose view;                          ///< the view the sweep was taken from
};

}  // namespace vantage::planner
