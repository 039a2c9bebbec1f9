#pragma once
/// @file
/// What one scan says once segmented (paper Algorithm 1, step 1): the table, the target's
/// points, the obstacles' points and the primitives fitted to them. Perception makes it from a
/// Scan; the belief update and the expected-utility computation read it.

#include <Eigen/Core>
#include <vector>

#include "planner/core/primitive.h"
#include "planner/core/scan.h"

namespace vantage::planner {

struct Observation {
  ViewPose view;
  Eigen::Vector3d sensor_origin_W = Eigen::Vector3d::Zero();    ///< mean sensor origin of the sweep
  Eigen::Vector4d table_plane_W = Eigen::Vector4d(0, 0, 1, 0);  ///< (n, d): n·p + d = 0, n up
  std::vector<Eigen::Vector3d> target_W;                        ///< the target cluster's points
  std::vector<Eigen::Vector3d> obstacle_W;  ///< every other point above the table
  std::vector<Eigen::Vector3d> table_W;     ///< table-plane inliers inside the table's extent
  std::vector<std::vector<int>> obstacle_clusters;  ///< indices into obstacle_W, per obstacle
  std::vector<ObstaclePrimitive> primitives;        ///< one per obstacle cluster
};

}  // namespace vantage::planner
