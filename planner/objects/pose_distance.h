#pragma once
/// @file
/// How far apart two orientations of one object class are, once the class's symmetry is
/// taken out: scoring (the chosen pose against the truth) and the decision's pose-agreement
/// termination use the same measure.

#include <Eigen/Core>

#include "planner/objects/object_database.h"

namespace vantage::planner {

/// Rotation angle (rad) between R_W_true and R_W_chosen modulo the class's symmetry: for a
/// class whose every label is a body of revolution about O's z axis only the tilt between the
/// z axes counts; when every label is n-fold symmetric the best of the n rotations counts;
/// otherwise the full rotation angle.
double RotationModuloSymmetry(const ObjectClass& object_class, const Eigen::Matrix3d& R_W_true,
                              const Eigen::Matrix3d& R_W_chosen);

}  // namespace vantage::planner
