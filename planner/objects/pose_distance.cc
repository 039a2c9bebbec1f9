// The angle between two orientations of one class, modulo the class's symmetry.

#include "planner/objects/pose_distance.h"

#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>
#include <numbers>
#include <numeric>

namespace vantage::planner {

double RotationModuloSymmetry(const ObjectClass& object_class, const Eigen::Matrix3d& R_W_true,
                              const Eigen::Matrix3d& R_W_chosen) {
  // The turns about O's z axis that map the whole shape onto itself: a body of revolution
  // allows any, an n-fold part those by 2π/n, a part without symmetry none. So the shape allows
  // the turns by 2π/g, g the gcd of its n-fold parts' orders (the pot: a revolution body and two
  // handles, 180°), and any turn when every part is of revolution (order 0 below).
  int order = 0;
  for (int label : object_class.cloud.label) {
    const SymmetryDef& def = object_class.Symmetry(label);
    if (def.type == SymmetryType::kRevolution) continue;
    order = def.type == SymmetryType::kNFold && def.order > 0 ? std::gcd(order, def.order) : 1;
    if (order == 1) break;
  }
  if (object_class.cloud.label.empty()) order = 1;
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
