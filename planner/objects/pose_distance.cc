// The angle between two orientations of one class, modulo the class's symmetry.

#include "planner/objects/pose_distance.h"

#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>
#include <numbers>
#include <numeric>

namespace vantage::planner {

int TurnSymmetryOrder(const ObjectClass& object_class, const Eigen::Vector3d& axis_O,
                      const Eigen::Vector3d& point_O) {
  if (object_class.cloud.label.empty() || !(axis_O.norm() > 0.0)) return 1;
  const Eigen::Vector3d axis = axis_O.normalized();
  // Same line: parallel axes, and the point of one on the other (to a micrometre).
  const auto on_line = [&](const SymmetryDef& def) {
    if (!(def.axis_O.norm() > 0.0)) return false;
    const Eigen::Vector3d a = def.axis_O.normalized();
    const Eigen::Vector3d offset = def.point_O - point_O;
    return std::abs(a.dot(axis)) > 1.0 - 1e-9 && (offset - offset.dot(axis) * axis).norm() < 1e-6;
  };
  // A body of revolution allows every turn, an n-fold part those by 2π/n, any other part none.
  int order = 0;
  for (int label : object_class.cloud.label) {
    const SymmetryDef& def = object_class.Symmetry(label);
    if (def.type == SymmetryType::kRevolution && on_line(def)) continue;
    order = def.type == SymmetryType::kNFold && def.order > 0 && on_line(def)
                ? std::gcd(order, def.order)
                : 1;
    if (order == 1) break;
  }
  return order;
}

double RotationModuloSymmetry(const ObjectClass& object_class, const Eigen::Matrix3d& R_W_true,
                              const Eigen::Matrix3d& R_W_chosen) {
  const int order =
      TurnSymmetryOrder(object_class, Eigen::Vector3d::UnitZ(), Eigen::Vector3d::Zero());
  const Eigen::Matrix3d R_rel = R_W_true.transpose() * R_W_chosen;  // in the true O frame
  if (order == 0) {
    // Only the tilt between the z axes counts; by atan2 (acos loses half the digits near 0).
    const Eigen::Vector3d z = R_rel.col(2);
    return std::atan2(z.cross(Eigen::Vector3d::UnitZ()).norm(), z.z());
  }
  double best = std::numbers::pi;
  for (int k = 0; k < order; ++k) {
    const Eigen::Matrix3d S =
        Eigen::AngleAxisd(2.0 * std::numbers::pi * k / order, Eigen::Vector3d::UnitZ())
            .toRotationMatrix();
    best = std::min(best, Eigen::AngleAxisd(R_rel * S.transpose()).angle());
  }
  return best;
}

}  // namespace vantage::planner
