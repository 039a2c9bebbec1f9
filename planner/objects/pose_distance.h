#pragma once
/// @file
/// How far apart two orientations of one object class are, once the class's symmetry is
/// taken out: scoring (the chosen pose against the truth) and the decision's pose-agreement
/// termination use the same measure.

#include <Eigen/Core>

#include "planner/objects/object_database.h"

namespace vantage::planner {

/// The turns about the line through `point_O` along `axis_O` that map the class's whole shape
/// onto itself: 0 when every label is a body of revolution about that line (any turn); g ≥ 2
/// when the labels not of revolution about it are all n-fold about it (the turns by 2π/g, g the
/// gcd of their orders: a revolution body with two opposite handles, 2); 1 otherwise (a label
/// without symmetry or about another line, or no labels).
int TurnSymmetryOrder(const ObjectClass& object_class, const Eigen::Vector3d& axis_O,
                      const Eigen::Vector3d& point_O);

/// Rotation angle (rad) between R_W_true and R_W_chosen modulo the symmetry of the whole shape
/// about O's z axis (TurnSymmetryOrder about it): when every label is a body of revolution only the
/// tilt between the z axes counts; when the labels other than those of revolution are all n-fold,
/// the best of the turns by 2π/g counts, g the gcd of their orders (a revolution body with two
/// opposite handles: 180°); otherwise (a label without symmetry, or no labels) the full rotation
/// angle.
double RotationModuloSymmetry(const ObjectClass& object_class, const Eigen::Matrix3d& R_W_true,
                              const Eigen::Matrix3d& R_W_chosen);

}  // namespace vantage::planner
