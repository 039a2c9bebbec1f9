#pragma once
/// @file
/// A robot loaded from URDF (through urdfdom): links with their visual and collision geometry
/// as triangle meshes, joints with origins, axes and limits, and forward kinematics.
///
/// The model is immutable once loaded. Joint values are a separate `JointValues` vector (one
/// entry per joint, in `joints()` order; entries of fixed joints are ignored), so one model
/// serves any number of states. Frames: R is the root link, L a link, J a joint frame, P a
/// joint's parent link, S a geometry's own frame.
///
/// Supported: fixed, revolute, continuous and prismatic joints; box, cylinder, sphere and mesh
/// (with scale) geometry; named and inline materials. Ignored: gazebo, transmission,
/// calibration, safety_controller and mimic tags (mimic joints move only when given a value),
/// textures (missing texture files are fine).

#include <Eigen/Geometry>
#include <array>
#include <filesystem>
#include <memory>
#include <string>
#include <string_view>
#include <vector>

#include "sim/core/triangle_mesh.h"
#include "sim/robot/package_paths.h"

namespace vantage::sim {

enum class ShapeType { kBox, kCylinder, kSphere, kMesh };

/// One visual or collision element of a link.
struct LinkShape {
  ShapeType type = ShapeType::kBox;
  Eigen::Vector3d box_size_m = Eigen::Vector3d::Zero();  ///< kBox: full extents in S
  double radius_m = 0.0;                                 ///< kCylinder (about S's z), kSphere
  double length_m = 0.0;                                 ///< kCylinder
  std::string mesh_uri;                                  ///< kMesh: as written in the URDF
  std::filesystem::path mesh_path;                       ///< kMesh: the resolved file
  Eigen::Vector3d mesh_scale = Eigen::Vector3d::Ones();  ///< kMesh
  Eigen::Isometry3d X_LS = Eigen::Isometry3d::Identity();
  /// The surface in S (primitives tessellated, mesh scale applied). Shared among shapes that
  /// use the same file and scale; never mutated.
  std::shared_ptr<const TriangleMesh> mesh;
  std::string material;  ///< material name, may be empty
  std::array<float, 4> rgba{0.7F, 0.7F, 0.7F, 1.0F};
};

struct RobotLink {
  std::string name;
  double mass_kg = 0.0;
  std::vector<LinkShape> visuals;
  std::vector<LinkShape> collisions;
  int parent_joint = -1;          ///< index into joints(); -1 for the root
  std::vector<int> child_joints;  ///< indices into joints(), in document order
};

enum class JointType { kFixed, kRevolute, kContinuous, kPrismatic };

struct RobotJoint {
  std::string name;
  JointType type = JointType::kFixed;
  int parent_link = -1;                                    ///< index into links()
  int child_link = -1;                                     ///< index into links()
  Eigen::Isometry3d X_PJ = Eigen::Isometry3d::Identity();  ///< joint origin in the parent link
  Eigen::Vector3d axis_J = Eigen::Vector3d::UnitX();       ///< unit axis, in J
  double lower = 0.0;     ///< rad or m (revolute, prismatic); unused otherwise
  double upper = 0.0;     ///< rad or m
  double velocity = 0.0;  ///< rad/s or m/s, 0 when the URDF gives none
  double effort = 0.0;    ///< N·m or N
  bool HasLimits() const { return type == JointType::kRevolute || type == JointType::kPrismatic; }
};

/// One value per joint, in RobotModel::joints() order: rad for revolute and continuous
/// joints, m for prismatic ones; fixed joints' entries are ignored.
using JointValues = std::vector<double>;

class RobotModel {
 public:
  /// Loads a URDF file; relative mesh paths resolve against the file's folder.
  /// @throws std::runtime_error naming the file: a missing file; malformed XML (with line and
  ///         column); a joint naming a link that no <link> defines (with the line); a model
  ///         urdfdom rejects (with its message); an unsupported joint type; a mesh whose URI
  ///         cannot be resolved or whose file is missing or unreadable (naming the URI and the
  ///         resolved path).
  static RobotModel LoadFile(const std::filesystem::path& urdf_file, const PackagePaths& packages);

  /// Loads URDF text. `base_dir` resolves relative mesh paths; `source` names the text in
  /// error messages. @throws std::runtime_error as LoadFile.
  static RobotModel FromString(std::string_view urdf_xml, const std::filesystem::path& base_dir,
                               const PackagePaths& packages, std::string_view source = "<string>");

  const std::string& name() const { return name_; }
  /// Links in topological order: the root first, every parent before its children.
  const std::vector<RobotLink>& links() const { return links_; }
  /// Joints in topological order of their child links.
  const std::vector<RobotJoint>& joints() const { return joints_; }
  int root_link() const { return 0; }

  /// Index of a link or joint, or -1 when there is none of that name.
  int FindLink(std::string_view name) const;
  int FindJoint(std::string_view name) const;
  /// As FindLink/FindJoint. @throws std::out_of_range naming the model and the link/joint.
  int LinkIndex(std::string_view name) const;
  int JointIndex(std::string_view name) const;

  /// All joints at 0, clamped into their limits.
  JointValues ZeroConfiguration() const;

  /// Pose of every link (links() order) with the root at X_WR.
  /// @throws std::invalid_argument when `q` has the wrong size, or a limited joint's value lies
  ///         outside [lower, upper] by more than 1e-9 (naming the joint, value and limits).
  std::vector<Eigen::Isometry3d> LinkPoses(
      const JointValues& q, const Eigen::Isometry3d& X_WR = Eigen::Isometry3d::Identity()) const;

  /// Pose of link `link` relative to link `ancestor` (which must lie on its path to the root),
  /// following only the joints between them. Cheaper than LinkPoses for one link.
  /// @throws std::invalid_argument as LinkPoses, or when `ancestor` is not an ancestor.
  Eigen::Isometry3d RelativePose(int ancestor, int link, const JointValues& q) const;

  /// The transform a joint applies at value `value`: X_PC = X_PJ · motion(value).
  Eigen::Isometry3d JointTransform(int joint, double value) const;

 private:
  std::string name_;
  std::vector<RobotLink> links_;
  std::vector<RobotJoint> joints_;
};

}  // namespace vantage::sim
