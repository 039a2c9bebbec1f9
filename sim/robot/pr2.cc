#include "sim/robot/pr2.h"

#include <algorithm>
#include <cstdlib>
#include <sstream>
#include <stdexcept>

namespace vantage::sim {
namespace {

void CheckRange(const char* what, double value, double lower, double upper) {
  constexpr double kTolerance = 1e-9;
  if (!(value >= lower - kTolerance && value <= upper + kTolerance)) {
    std::ostringstream message;
    message << what << " " << value << " lies outside [" << lower << ", " << upper << "]";
    throw std::invalid_argument(message.str());
  }
}

}  // namespace

std::filesystem::path DefaultPr2UrdfPath() {
  if (const char* env = std::getenv("VANTAGE_PR2_URDF"); env != nullptr && *env != '\0') {
    return env;
  }
  return std::filesystem::path(VANTAGE_SIM_SOURCE_DIR) / "robots" / "pr2" / "pr2.urdf";
}

const std::vector<TuckedArm>& TuckedArmPose() {
  // The PR2's standard tuck (pr2_tuck_arms' "tuck" pose): forearms folded in front of the torso.
  static const std::vector<TuckedArm> pose = {
      {"r_shoulder_pan_joint", -0.023593},    {"r_shoulder_lift_joint", 1.1072800},
      {"r_upper_arm_roll_joint", -1.5566882}, {"r_elbow_flex_joint", -2.124408},
      {"r_forearm_roll_joint", -1.4175},      {"r_wrist_flex_joint", -1.8417},
      {"r_wrist_roll_joint", 0.21436},        {"l_shoulder_pan_joint", 0.06024},
      {"l_shoulder_lift_joint", 1.248526},    {"l_upper_arm_roll_joint", 1.789070},
      {"l_elbow_flex_joint", -1.683386},      {"l_forearm_roll_joint", -1.7343417},
      {"l_wrist_flex_joint", -0.0962141},     {"l_wrist_roll_joint", -0.0864407},
  };
  return pose;
}

Pr2Model::Pr2Model(RobotModel robot) : robot_(std::move(robot)) {
  auto require_joint = [&](const char* name, JointType type, const char* type_name) {
    const int j = robot_.FindJoint(name);
    if (j < 0 || robot_.joints()[static_cast<std::size_t>(j)].type != type) {
      throw std::runtime_error("robot '" + robot_.name() + "' is not a usable PR2: it needs a " +
                               type_name + " joint '" + name + "'");
    }
    return j;
  };
  auto require_link = [&](const char* name) {
    const int l = robot_.FindLink(name);
    if (l < 0) {
      throw std::runtime_error("robot '" + robot_.name() +
                               "' is not a usable PR2: it needs a link '" + name + "'");
    }
    return l;
  };
  if (robot_.links().front().name != "base_footprint") {
    throw std::runtime_error("robot '" + robot_.name() +
                             "' is not a usable PR2: its root link is not base_footprint");
  }
  torso_joint_ = require_joint("torso_lift_joint", JointType::kPrismatic, "prismatic");
  tilt_joint_ = require_joint("laser_tilt_mount_joint", JointType::kRevolute, "revolute");
  laser_link_ = require_link("laser_tilt_link");
  palm_link_ = require_link("r_gripper_palm_link");
  tool_link_ = require_link("r_gripper_tool_frame");
  for (int j : robot_.links()[static_cast<std::size_t>(palm_link_)].child_joints) {
    if (robot_.joints()[static_cast<std::size_t>(j)].type == JointType::kPrismatic) {
      finger_joints_.push_back(j);
    }
  }
  tucked_ = robot_.ZeroConfiguration();
  for (const TuckedArm& arm : TuckedArmPose()) {
    if (const int j = robot_.FindJoint(arm.joint); j >= 0)
      tucked_[static_cast<std::size_t>(j)] = arm.value;
  }
}

Pr2Model Pr2Model::Load(const std::filesystem::path& urdf_file, const PackagePaths& packages) {
  return Pr2Model(RobotModel::LoadFile(urdf_file, packages));
}

Pr2Model Pr2Model::LoadDefault() { return Load(DefaultPr2UrdfPath(), PackagePaths()); }

double Pr2Model::torso_min_m() const {
  return robot_.joints()[static_cast<std::size_t>(torso_joint_)].lower;
}
double Pr2Model::torso_max_m() const {
  return robot_.joints()[static_cast<std::size_t>(torso_joint_)].upper;
}
double Pr2Model::torso_speed_mps() const {
  return robot_.joints()[static_cast<std::size_t>(torso_joint_)].velocity;
}
double Pr2Model::tilt_min_rad() const {
  return robot_.joints()[static_cast<std::size_t>(tilt_joint_)].lower;
}
double Pr2Model::tilt_max_rad() const {
  return robot_.joints()[static_cast<std::size_t>(tilt_joint_)].upper;
}

JointValues Pr2Model::Configuration(double torso_m, double tilt_rad) const {
  CheckRange("torso height (m)", torso_m, torso_min_m(), torso_max_m());
  CheckRange("laser tilt (rad)", tilt_rad, tilt_min_rad(), tilt_max_rad());
  JointValues q = tucked_;
  q[static_cast<std::size_t>(torso_joint_)] = std::clamp(torso_m, torso_min_m(), torso_max_m());
  q[static_cast<std::size_t>(tilt_joint_)] = std::clamp(tilt_rad, tilt_min_rad(), tilt_max_rad());
  return q;
}

Eigen::Isometry3d Pr2Model::X_BL(double torso_m, double tilt_rad) const {
  return robot_.RelativePose(robot_.root_link(), laser_link_, Configuration(torso_m, tilt_rad));
}

std::vector<BodyGeometry> Pr2Model::GripperGeometry(const Eigen::Isometry3d& X_WG,
                                                    double opening_m) const {
  JointValues q = tucked_;
  double per_finger = opening_m;
  if (!finger_joints_.empty()) per_finger = opening_m / static_cast<double>(finger_joints_.size());
  for (int j : finger_joints_) {
    const RobotJoint& joint = robot_.joints()[static_cast<std::size_t>(j)];
    CheckRange("gripper opening per finger (m)", per_finger, joint.lower, joint.upper);
    q[static_cast<std::size_t>(j)] = std::clamp(per_finger, joint.lower, joint.upper);
  }
  const Eigen::Isometry3d X_PG = robot_.RelativePose(palm_link_, tool_link_, q);
  const Eigen::Isometry3d X_WP = X_WG * X_PG.inverse();
  std::vector<int> links = {palm_link_};
  for (int j : finger_joints_)
    links.push_back(robot_.joints()[static_cast<std::size_t>(j)].child_link);
  const std::vector<std::shared_ptr<const TriangleMesh>> meshes = LinkCollisionMeshes(robot_);
  std::vector<BodyGeometry> bodies;
  for (int link : links) {
    const auto& mesh = meshes[static_cast<std::size_t>(link)];
    if (!mesh) continue;
    BodyGeometry body;
    body.body_id = static_cast<int>(bodies.size());
    body.kind = BodyKind::kRobot;
    body.name = robot_.links()[static_cast<std::size_t>(link)].name;
    body.mesh = mesh;
    body.X_WB = X_WP * robot_.RelativePose(palm_link_, link, q);
    body.rgba = {0.3F, 0.3F, 0.32F, 1.0F};
    bodies.push_back(std::move(body));
  }
  return bodies;
}

std::vector<std::shared_ptr<const TriangleMesh>> LinkCollisionMeshes(const RobotModel& model) {
  std::vector<std::shared_ptr<const TriangleMesh>> meshes(model.links().size());
  for (std::size_t l = 0; l < model.links().size(); ++l) {
    const RobotLink& link = model.links()[l];
    if (link.collisions.empty()) continue;
    TriangleMesh merged;
    for (const LinkShape& shape : link.collisions)
      Append(merged, Transformed(*shape.mesh, shape.X_LS));
    meshes[l] = std::make_shared<const TriangleMesh>(std::move(merged));
  }
  return meshes;
}

}  // namespace vantage::sim
