#pragma once
/// @file
/// Planar poses on the table and the angle helpers the planner uses everywhere.
///
/// Objects rest on the table in a stable pose, so their pose in the world W is a stable
/// orientation (from the object database) composed with a planar pose: a translation (x, y) on
/// the table and a yaw about W's z axis. Registration searches only those three numbers.

#include <Eigen/Geometry>

namespace vantage::planner {

/// Wraps an angle to [-π, π). Exact for inputs already in range; NaN stays NaN.
double WrapAngle(double angle_rad);

/// Signed shortest rotation from `from_rad` to `to_rad`, in [-π, π).
double AngleDifference(double to_rad, double from_rad);

/// A pose on a horizontal plane: translation (x_m, y_m) and a rotation yaw_rad about +z.
struct PlanarPose {
  double x_m = 0.0;
  double y_m = 0.0;
  double yaw_rad = 0.0;

  bool operator==(const PlanarPose&) const = default;
};

/// The rigid transform of a planar pose lifted to height `z_m`: R = Rz(yaw), t = (x, y, z).
Eigen::Isometry3d ToIsometry(const PlanarPose& pose, double z_m = 0.0);

/// The planar part of a transform: (t.x, t.y) and the yaw of its x axis projected on the
/// xy-plane, wrapped to [-π, π). Roll and pitch are dropped, as is t.z.
PlanarPose ToPlanarPose(const Eigen::Isometry3d& X);

/// Yaw angle about +z of a rotation's x axis, in [-π, π). For a rotation whose x axis is
/// vertical the yaw of its y axis minus π/2 is used instead, so the answer stays defined.
double YawOf(const Eigen::Matrix3d& R);

}  // namespace vantage::planner
