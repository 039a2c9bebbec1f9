#pragma once
/// @file
/// A hypothesis φ over the target's state (paper eq. 8): a class of the object database and a
/// pose in W on the table. Perception creates them (one per candidate class, stable pose and
/// symmetric pose); the belief update weighs them.

#include <Eigen/Geometry>
#include <string>
#include <vector>

namespace vantage::planner {

struct Hypothesis {
  std::string class_name;
  int class_index = -1;          ///< index into ObjectDatabase::classes()
  int stable_pose_index = -1;    ///< index into that class's stable_poses
  int symmetric_pose_index = 0;  ///< which of the j poses spread about the symmetry axis
  Eigen::Isometry3d X_WO = Eigen::Isometry3d::Identity();
  double fitness_m = 0.0;  ///< registration error e: mean corresponding-point distance
  std::vector<Eigen::Vector3d> cloud_W;    ///< the class's template points at X_WO
  std::vector<Eigen::Vector3d> normals_W;  ///< their outward unit normals at X_WO
  std::vector<Eigen::Isometry3d> X_WG;     ///< the class's grasps (ObjectClass::grasps) at X_WO
  double p = 0.0;                          ///< unnormalised belief p_ψ(φ) (paper eq. 15)
  /// One of j poses spread about an axis of revolution stands for the whole sector of rotations
  /// about it nearest to it: sector_rad = 2π/j (0 when the pose is determined or the symmetry
  /// is an exact n-fold one), about the
  /// axis sector_axis_W through sector_point_W. The prior checks use it (BeliefParams).
  double sector_rad = 0.0;
  Eigen::Vector3d sector_axis_W = Eigen::Vector3d::UnitZ();
  Eigen::Vector3d sector_point_W = Eigen::Vector3d::Zero();
};

}  // namespace vantage::planner
