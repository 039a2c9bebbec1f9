#pragma once
/// @file
/// Stable resting poses of a rigid object on a horizontal plane: from the convex hull and the
/// centre of mass (a hull face whose projected centre of mass falls inside it), with the
/// probability of each estimated by quasi-static drops, and a check of each pose by dropping the
/// object in a small private Bullet world.

#include <Eigen/Geometry>
#include <optional>
#include <vector>

#include "planner/objects/object_database.h"
#include "sim/core/triangle_mesh.h"

namespace vantage::sim {

struct StablePoseOptions {
  /// Directions of the quasi-static drop estimate (a Fibonacci sphere).
  int directions = 4096;
  /// Poses rarer than this are dropped (and the rest renormalised).
  double min_probability = 0.01;
  /// The projected centre of mass must lie this far inside the face, m.
  double inside_margin_m = 0.001;
  /// When the whole object is a body of revolution about this axis (unit, in O, through
  /// `axis_point_O`), faces with the same tilt to the axis are one pose.
  std::optional<Eigen::Vector3d> revolution_axis_O;
  Eigen::Vector3d axis_point_O = Eigen::Vector3d::Zero();
  /// When the whole object is n-fold symmetric about `nfold_axis_O` (order ≥ 2), faces that
  /// one of its rotations maps onto each other are one pose.
  int nfold_order = 0;
  Eigen::Vector3d nfold_axis_O = Eigen::Vector3d::UnitZ();
  /// Hull faces are merged into one support facet when their normals lie within
  /// `ridge_merge_rad` of the largest one's and their vertices within `ridge_merge_depth_m` of
  /// its plane: the object balances on such a shallow ridge (a polygonal rim plus a handle's
  /// end) as on one face.
  double ridge_merge_rad = 1.0 * 3.14159265358979323846 / 180.0;
  double ridge_merge_depth_m = 0.0005;
  /// Resting faces whose normals lie closer than this (and rest O's origin at heights within
  /// 2 mm) are one pose: neighbouring facets of a faceted round side are one way of lying.
  double merge_angle_rad = 12.0 * 3.14159265358979323846 / 180.0;
};

/// Stable poses of the solid a mesh bounds, with centre of mass `com_O`, most probable first.
/// Each pose's R_PO turns its resting face's outward normal to −z of the plane frame P with the
/// smallest rotation; z_m is the height of O's origin above the plane.
std::vector<planner::StablePose> ComputeStablePoses(const TriangleMesh& mesh_O,
                                                    const Eigen::Vector3d& com_O,
                                                    const StablePoseOptions& options = {});

/// What became of one drop.
struct DropResult {
  double tilt_error_rad = 0.0;  ///< angle between the pose's and the final "down" direction in O
  double final_speed_m_s = 0.0;
  double final_height_error_m = 0.0;  ///< final height of O's origin minus the pose's z_m
  Eigen::Vector3d final_down_O = -Eigen::Vector3d::UnitZ();  ///< where "down" ended, in O
};

/// Drops the object (convex pieces in O, centre of mass, mass) from `drop_height_m` above the
/// plane in `pose`, lets it settle in Bullet (2 s at 240 Hz) and reports where it ended. For a
/// body of revolution (`revolution_axis_O`), the tilt error compares tilts to the axis, since
/// rolling about the axis leaves the pose the same.
/// `start_tilt_P` rotates the starting orientation (R = start_tilt_P · R_PO, in the plane frame)
/// to test that the pose also catches an object dropped slightly off it; the error is always
/// measured against `pose`.
DropResult DropOnPlane(const std::vector<TriangleMesh>& convex_pieces_O,
                       const Eigen::Vector3d& com_O, double mass_kg,
                       const planner::StablePose& pose, double drop_height_m = 0.01,
                       const std::optional<Eigen::Vector3d>& revolution_axis_O = std::nullopt,
                       const Eigen::Matrix3d& start_tilt_P = Eigen::Matrix3d::Identity());

/// Checks a pose the way the generator does: dropped from 1 cm and 2 cm, and from 1 cm tilted
/// by 0.5° about the plane's x and y axes both ways; returns the drop with the largest tilt
/// error.
DropResult WorstDrop(const std::vector<TriangleMesh>& convex_pieces_O, const Eigen::Vector3d& com_O,
                     double mass_kg, const planner::StablePose& pose,
                     const std::optional<Eigen::Vector3d>& revolution_axis_O = std::nullopt);

/// The tilt tolerance a drop must meet (issue: "ends within 2° of it").
inline constexpr double kStablePoseTolerance_rad = 2.0 * 3.14159265358979323846 / 180.0;

}  // namespace vantage::sim
