#include "planner/core/pose.h"

#include <cmath>
#include <numbers>

namespace vantage::planner {

double WrapAngle(double angle_rad) {
  constexpr double kPi = std::numbers::pi;
  if (angle_rad >= -kPi && angle_rad < kPi) return angle_rad;
  double wrapped = std::fmod(angle_rad + kPi, 2.0 * kPi);
  if (wrapped < 0.0) wrapped += 2.0 * kPi;
  wrapped -= kPi;
  // fmod can round up to exactly π for inputs just below an odd multiple of π.
  if (wrapped >= kPi) wrapped -= 2.0 * kPi;
  return wrapped;
}

double AngleDifference(double to_rad, double from_rad) { return WrapAngle(to_rad - from_rad); }

Eigen::Isometry3d ToIsometry(const PlanarPose& pose, double z_m) {
  Eigen::Isometry3d X = Eigen::Isometry3d::Identity();
  X.linear() = Eigen::AngleAxisd(pose.yaw_rad, Eigen::Vector3d::UnitZ()).toRotationMatrix();
  X.translation() = Eigen::Vector3d(pose.x_m, pose.y_m, z_m);
  return X;
}

double YawOf(const Eigen::Matrix3d& R) {
  const Eigen::Vector3d x_axis = R.col(0);
  if (std::hypot(x_axis.x(), x_axis.y()) > 1e-9) {
    return WrapAngle(std::atan2(x_axis.y(), x_axis.x()));
  }
  const Eigen::Vector3d y_axis = R.col(1);
  return WrapAngle(std::atan2(y_axis.y(), y_axis.x()) - std::numbers::pi / 2.0);
}

PlanarPose ToPlanarPose(const Eigen::Isometry3d& X) {
  return PlanarPose{X.translation().x(), X.translation().y(), YawOf(X.linear())};
}

}  // namespace vantage::planner
