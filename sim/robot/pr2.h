#pragma once
/// @file
/// The PR2 as the harness uses it: a RobotModel plus the joints and links that matter (torso,
/// tilting laser, right gripper) and the fixed pose of everything else (arms tucked, head
/// level). Frames: B is base_footprint (on the floor under the base centre, x forward), L is
/// laser_tilt_link (the tilt laser's origin), G is r_gripper_tool_frame (see
/// planner/objects/object_database.h for G's axes).

#include <Eigen/Geometry>
#include <filesystem>
#include <vector>

#include "sim/core/world_geometry.h"
#include "sim/robot/robot_model.h"

namespace vantage::sim {

/// The project's PR2 URDF: $VANTAGE_PR2_URDF if set, else robots/pr2/pr2.urdf of the checkout.
std::filesystem::path DefaultPr2UrdfPath();

/// Joint values of the tucked arm pose (the PR2's standard "tuck arms" configuration), by
/// joint name; every arm joint of the model not listed stays at 0.
struct TuckedArm {
  const char* joint;
  double value;
};
/// The tucked pose used for both arms.
const std::vector<TuckedArm>& TuckedArmPose();

class Pr2Model {
 public:
  /// Takes a loaded model and checks that it has what the harness needs: base_footprint,
  /// torso_lift_joint (prismatic), laser_tilt_mount_joint (revolute), laser_tilt_link and
  /// r_gripper_palm_link / r_gripper_tool_frame.
  /// @throws std::runtime_error naming the missing joint or link.
  explicit Pr2Model(RobotModel robot);

  /// Loads and checks a PR2 URDF. @throws std::runtime_error as RobotModel::LoadFile and above.
  static Pr2Model Load(const std::filesystem::path& urdf_file, const PackagePaths& packages);
  /// Loads DefaultPr2UrdfPath() (no packages needed: the project's model uses primitives).
  static Pr2Model LoadDefault();

  const RobotModel& robot() const { return robot_; }

  double torso_min_m() const;
  double torso_max_m() const;
  /// Torso lift speed from the URDF limit, m/s (0.013 on the PR2).
  double torso_speed_mps() const;
  double tilt_min_rad() const;
  double tilt_max_rad() const;

  /// Every joint: arms tucked, torso at `torso_m`, laser tilted by `tilt_rad`, head at 0,
  /// grippers closed. @throws std::invalid_argument when torso or tilt lie outside their limits.
  JointValues Configuration(double torso_m, double tilt_rad = 0.0) const;

  /// X_BL: laser_tilt_link in base_footprint for a torso height and tilt angle.
  /// @throws std::invalid_argument as Configuration.
  Eigen::Isometry3d X_BL(double torso_m, double tilt_rad) const;

  /// The right gripper alone (palm and both fingers, with their collision geometry) placed so
  /// that its tool frame G is at X_WG, fingers `opening_m` apart (0 ≤ opening ≤ 0.09 m).
  /// Bodies have kind kRobot, their link names, and ids 0, 1, 2, ...
  /// @throws std::invalid_argument when the opening is outside the finger limits.
  std::vector<BodyGeometry> GripperGeometry(const Eigen::Isometry3d& X_WG, double opening_m) const;

  int torso_joint() const { return torso_joint_; }
  int tilt_joint() const { return tilt_joint_; }
  int laser_link() const { return laser_link_; }

 private:
  RobotModel robot_;
  int torso_joint_ = -1;
  int tilt_joint_ = -1;
  int laser_link_ = -1;
  int palm_link_ = -1;
  int tool_link_ = -1;
  std::vector<int> finger_joints_;  // prismatic finger joints under the palm (may be empty)
  JointValues tucked_;              // the configuration at torso 0, tilt 0
};

/// One mesh per link holding all its collision shapes, in the link frame (empty for links
/// without collision geometry). Indexed like model.links().
std::vector<std::shared_ptr<const TriangleMesh>> LinkCollisionMeshes(const RobotModel& model);

}  // namespace vantage::sim
