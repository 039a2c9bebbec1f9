#pragma once
/// @file
/// The object database (paper Fig 2): per class a mesh, a template cloud with per-point symmetry
/// labels, symmetry definitions, stable resting poses and grasp poses. One loader serves the
/// planner (clouds, labels, grasps, stable poses) and the sim (meshes, decomposition, mass).
///
/// Frames: O is the object frame (z up when resting on its base, origin at the centre of the
/// resting face). G is the PR2 gripper tool frame (r_gripper_tool_frame): origin midway between
/// the fingertips, +x the approach direction (palm → fingertips), ±y the direction the fingers
/// close along, z = x × y.

#include <Eigen/Geometry>
#include <filesystem>
#include <string>
#include <string_view>
#include <vector>

namespace vantage::planner {

/// How a set of template points may move without changing the object's shape.
enum class SymmetryType {
  kNone,        ///< no motion: these points pin the pose down
  kRevolution,  ///< any rotation about the axis (a body of revolution)
  kNFold,       ///< rotations by multiples of 2π/order about the axis
};

/// "Points carrying `label` are invariant under `type` about the axis through `point_O`."
struct SymmetryDef {
  int label = 0;
  SymmetryType type = SymmetryType::kNone;
  Eigen::Vector3d axis_O = Eigen::Vector3d::UnitZ();  ///< unit axis, in O
  Eigen::Vector3d point_O = Eigen::Vector3d::Zero();  ///< a point on the axis, m, in O
  int order = 0;                                      ///< n for kNFold, else 0
};

/// Points sampled evenly on the surface, with outward unit normals and a symmetry label each.
/// Invariant: the three vectors have equal length.
struct TemplateCloud {
  std::vector<Eigen::Vector3d> p_O;  ///< m, in O
  std::vector<Eigen::Vector3d> n_O;  ///< unit, in O
  std::vector<int> label;            ///< a SymmetryDef::label of the class
};

/// A way the object rests on a horizontal plane. The object's pose on a table whose top is the
/// plane z = h in W is X_WO = ToIsometry(planar, h) * X_PO, where P is a plane frame (z up,
/// origin on the plane) and X_PO = [R_PO, (0, 0, z_m)].
struct StablePose {
  Eigen::Matrix3d R_PO = Eigen::Matrix3d::Identity();  ///< orientation of O on the plane
  double z_m = 0.0;                                    ///< height of O's origin above the plane
  double probability = 0.0;  ///< share of random drops that end in this pose (sums to 1)
  /// Indices into ObjectClass::grasps of the grasps usable while the object rests in this pose
  /// (ascending): the open gripper at X_PG = X_PO · X_OG, and along the last 0.10 m of its
  /// straight approach (−x of G), stays above the table plane z = 0 of P. Yaw and position on
  /// the table do not change this; the table must still be checked for grasps of an object that
  /// is not resting in one of its stable poses.
  std::vector<int> grasp_indices;

  Eigen::Isometry3d X_PO() const;
};

/// A grasp of the PR2 gripper, X_OG in the object frame, checked against the mesh.
struct Grasp {
  std::string name;
  Eigen::Isometry3d X_OG = Eigen::Isometry3d::Identity();
  double opening_m = 0.0;  ///< finger gap before closing, ≤ 0.09 m
};

/// One class of the database, as loaded and validated.
struct ObjectClass {
  std::string name;
  Eigen::Vector3d extent_m = Eigen::Vector3d::Zero();  ///< bounding-box size in O
  double mass_kg = 0.0;
  Eigen::Vector3d com_O = Eigen::Vector3d::Zero();  ///< centre of mass, m, in O
  std::string source;  ///< where the dimensions (or the mesh) come from, as object.yaml says
  std::vector<SymmetryDef> symmetries;
  std::vector<StablePose> stable_poses;
  std::vector<Grasp> grasps;
  TemplateCloud cloud;
  std::filesystem::path mesh_file;                         ///< absolute, watertight, in O
  std::vector<std::filesystem::path> decomposition_files;  ///< absolute, convex pieces, in O

  /// The symmetry definition for `label`. @throws std::out_of_range if the class has none.
  const SymmetryDef& Symmetry(int label) const;

  /// Whether grasps[grasp_index] is usable while the object rests in stable_poses[pose_index]
  /// (see StablePose::grasp_indices). @throws std::out_of_range for an index out of range.
  bool GraspUsableInPose(int pose_index, int grasp_index) const;
  /// The grasps usable in stable_poses[pose_index], in the order of `grasps`.
  /// @throws std::out_of_range for an index out of range.
  std::vector<const Grasp*> UsableGrasps(int pose_index) const;
};

/// The loaded database. Immutable once loaded; cheap to pass by const reference.
class ObjectDatabase {
 public:
  /// Loads every `<dir>/<class>/object.yaml` (classes sorted by name).
  /// @throws std::runtime_error naming the file and field for anything missing or malformed.
  static ObjectDatabase Load(const std::filesystem::path& dir);

  const std::filesystem::path& dir() const { return dir_; }
  const std::vector<ObjectClass>& classes() const { return classes_; }
  /// @throws std::out_of_range listing the known classes when `name` is not one of them.
  const ObjectClass& Find(std::string_view name) const;
  bool Contains(std::string_view name) const;

 private:
  std::filesystem::path dir_;
  std::vector<ObjectClass> classes_;
};

/// The default database location: $VANTAGE_OBJECT_DB if set, else the checkout's assets/objects.
std::filesystem::path DefaultObjectDatabaseDir();

/// The object.yaml format version this loader reads (the file's `format_version` field).
/// Version 2 added `usable_grasps` to every stable pose.
inline constexpr int kObjectFormatVersion = 2;
/// The PR2 gripper's largest finger gap, m (r_gripper_joint upper limit).
inline constexpr double kMaxGripperOpening_m = 0.09;

/// Loads one class from `<class_dir>/object.yaml`, validating every field and file it names.
/// @throws std::runtime_error naming the file and field for anything missing or malformed.
ObjectClass LoadObjectClass(const std::filesystem::path& class_dir);

/// Reads a template cloud from a PCD file with fields x y z normal_x normal_y normal_z label
/// (ASCII or binary; PCL's pcl::PointXYZLNormal layout). Normals are renormalised.
/// @throws std::runtime_error naming the file (and field) when it is missing, unreadable,
///         lacks a field, is empty, or holds a non-finite value or a zero normal.
TemplateCloud ReadTemplateCloud(const std::filesystem::path& pcd_file);

/// Writes a template cloud as binary PCD (same bytes for the same cloud), through a temporary
/// file renamed into place. @throws std::runtime_error when the cloud's vectors differ in length
/// or the file cannot be written.
void WriteTemplateCloud(const TemplateCloud& cloud, const std::filesystem::path& pcd_file);

/// Name of a symmetry type as object.yaml spells it: "none", "revolution", "n-fold".
std::string_view ToString(SymmetryType type);

}  // namespace vantage::planner
