#pragma once
/// @file
/// Obstacle primitives (paper V-D, Fig 4): a sphere or a cylinder cut by two horizontal planes
/// (the table and the obstacle's top), or an oriented box, the conservative fallback. Perception
/// fits them to obstacle clusters; the decision step casts rays against them to predict what a
/// hypothesis would look like from another view (virtual occlusion).
///
/// All in W, whose z axis is up and normal to the table.

#include <Eigen/Geometry>
#include <optional>

namespace vantage::planner {

struct ObstaclePrimitive {
  enum class Kind { kSphere, kCylinder, kBox };
  Kind kind = Kind::kBox;

  // kSphere: centre and radius. kCylinder: a point on the axis, unit axis and radius.
  Eigen::Vector3d center_W = Eigen::Vector3d::Zero();
  Eigen::Vector3d axis_W = Eigen::Vector3d::UnitZ();
  double radius_m = 0.0;
  // kSphere and kCylinder occupy only the slab z_min_m ≤ z ≤ z_max_m.
  double z_min_m = 0.0;
  double z_max_m = 0.0;

  // kBox: the box frame B in W and half the box's size along B's axes.
  Eigen::Isometry3d X_WB = Eigen::Isometry3d::Identity();
  Eigen::Vector3d half_extents_m = Eigen::Vector3d::Zero();
};

/// Whether `p_W` lies inside the primitive's volume (boundary counts as inside).
bool Contains(const ObstaclePrimitive& primitive, const Eigen::Vector3d& p_W);

/// The smallest t in [0, t_max] at which origin_W + t·direction_W lies on the primitive's
/// boundary, or nullopt if the segment misses it. `direction_W` need not be unit; t is in units
/// of its length. A segment starting inside the volume hits at t = 0.
std::optional<double> IntersectRay(const ObstaclePrimitive& primitive,
                                   const Eigen::Vector3d& origin_W,
                                   const Eigen::Vector3d& direction_W, double t_max);

}  // namespace vantage::planner
