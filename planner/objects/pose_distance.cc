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
  bool all_revolution = !object_class.cloud.label.empty();
  int n_fold = 1;
  for (int label : object_class.cloud.label) {
    const SymmetryDef& def = object_class.Symmetry(label);
    if (def.type != SymmetryType::kRevolution) all_revolution = false;
  }
  if (!all_revolution) {
    // n-fold symmetry counts when every label shares it.
    int common = 0;
    bool all_nfold = !object_class.cloud.label.empty();
    for (int label : object_class.cloud.label) {
      const SymmetryDef& def = object_class.Symmetry(label);
      if (def.type != SymmetryType::kNFold) {
        all_nfold = false;
        break;
      }
      common = common == 0 ? def.order : std::gcd(common, def.order);
    }
    if (all_nfold && common > 1) n_fold = common;
  }
  const Eigen::Matrix3d R_rel = R_W_true.transpose() * R_W_chosen;  // in the true O frame
  if (all_revolution) {
    // The angle between the z axes, by atan2 (acos loses half the digits near 0).
    const Eigen::Vector3d z = R_rel.col(2);
    return std::atan2(z.cross(Eigen::Vector3d::UnitZ()).norm(), z.z());
  }
  double best = std::numbers::pi;
  for (int k = 0; k < n_fold; ++k) {
    const Eigen::Matrix3d S =
        Eigen::AngleAxisd(2.0 * std::numbers::pi * k / n_fold, Eigen::Vector3d::UnitZ())
            .toRotationMatrix();
    best = std::min(best, Eigen::AngleAxisd(R_rel * S.transpose()).angle());
  }
  return best;
}

}  // namespace vantage::planner
