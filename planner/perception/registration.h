#pragma once
/// @file
/// Registration of a database class to the target cluster (paper V-A), restricted to the three
/// degrees of freedom an object resting on the table has: x, y and yaw, for each of the class's
/// stable poses. FPFH correspondences (gated by height above the table and the normal's vertical
/// component, both kept by a planar motion), SAC-IA on pairs of correspondences solved in 2D,
/// then ICP whose every step is the closed-form 2D Procrustes solution (exact for x, y, yaw:
/// a planar motion leaves the z residual unchanged), from several distinct SAC-IA starts.
///
/// Frames: T is the table frame (z along the table normal, origin on the table under the target
/// centroid); P is a stable pose's plane frame (StablePose in object_database.h). The result
/// is X_TP, a planar pose, and X_WO = X_WT · X_TP · X_PO.

#include <Eigen/Geometry>
#include <cstdint>
#include <string>
#include <vector>

#include "common/point_grid.h"
#include "planner/core/observation.h"
#include "planner/core/pose.h"
#include "planner/objects/object_database.h"
#include "planner/perception/fpfh.h"
#include "planner/perception/near_table.h"
#include "planner/perception/params.h"

namespace vantage::planner {

/// One class prepared for registration: model features (computed once, offline, since FPFH is
/// invariant to the pose) and per stable pose the template in P with its search grid.
/// Built by PrepareModel with the registration fields of PerceptionParams; use it only with
/// the same values of registration_voxel_m and fpfh_radius_m.
struct RegistrationModel {
  struct PoseModel {
    int stable_pose_index = -1;
    Eigen::Isometry3d X_PO = Eigen::Isometry3d::Identity();
    common::PointGrid template_P;              ///< every template point, in P
    std::vector<Eigen::Vector3d> normal_P;     ///< their outward unit normals, in P
    perception::NearTable near_P;              ///< O(1) near-neighbour table for ICP, SAC-IA
    std::vector<Eigen::Vector3d> feature_p_P;  ///< feature points, in P
    std::vector<double> feature_nz;            ///< their normals' vertical component
    std::vector<int> feature_by_height;        ///< feature indices sorted by p.z
    std::vector<double> sorted_height;         ///< p.z in that order
    /// Points (xy in P) of the class's body-of-revolution axes that are vertical in this pose:
    /// rotating about them is a planar motion, so ICP is also restarted from the best pose
    /// turned about them (a handle that SAC-IA missed is found that way).
    std::vector<Eigen::Vector2d> revolution_axes_xy;
    /// What a planar motion cannot change, for pruning: the template's highest point above
    /// the plane and the diameter of its footprint (largest xy distance of two points), m.
    double top_m = 0.0;
    double footprint_diameter_m = 0.0;
  };
  int class_index = -1;
  std::string class_name;
  std::vector<int> labels;         ///< symmetry label per template point
  std::vector<int> feature_index;  ///< template index of each feature point
  std::vector<perception::Fpfh> features;
  std::vector<PoseModel> poses;  ///< one per stable pose, in the class's order
};

/// Prepares one class. `class_index` is stored in the model (its place in the database).
RegistrationModel PrepareModel(const ObjectClass& object_class, int class_index,
                               const PerceptionParams& params);

/// The target cluster in the table frame T, with normals (facing the sensor) and FPFH.
struct RegistrationTarget {
  Eigen::Isometry3d X_WT = Eigen::Isometry3d::Identity();
  std::vector<Eigen::Vector3d> p_T;
  std::vector<Eigen::Vector3d> n_T;
  std::vector<perception::Fpfh> features;
  double top_m = 0.0;                 ///< highest point above the table
  double footprint_diameter_m = 0.0;  ///< largest xy distance of two points
};

/// Voxel-filters the observation's target (registration_voxel_m) and computes its features.
RegistrationTarget PrepareTarget(const Observation& observation, const PerceptionParams& params);
/// PrepareTarget's frame, points, normals and top without the FPFH features and the footprint
/// diameter: what ICP and the fitness read (per-step tracking).
RegistrationTarget PrepareTargetGeometry(const Observation& observation,
                                         const PerceptionParams& params);

/// The outcome of registering one (class, stable pose).
struct PlanarRegistration {
  bool ok = false;  ///< false when no SAC-IA sample was consistent (no correspondences)
  /// True when the pose was not registered because the target cannot be this stable pose of
  /// the class: it stands taller, or its footprint is wider, than the template by more than
  /// prune_tolerance_m (occlusion only ever makes a view smaller). Then ok is false.
  bool pruned = false;
  int class_index = -1;
  int stable_pose_index = -1;
  PlanarPose X_TP;  ///< pose of the plane frame P in T
  Eigen::Isometry3d X_WO = Eigen::Isometry3d::Identity();
  /// e: mean over target points of min(distance to the nearest template point, fitness_cap_m).
  double fitness_m = 0.0;
  double inlier_fraction = 0.0;  ///< share of target points within correspondence_distance_m
  /// Sorted distinct symmetry labels of the template points that are some target point's
  /// nearest neighbour within correspondence_distance_m (labels with fewer than
  /// label_min_share of those correspondences, or fewer than 3, are left out).
  std::vector<int> corresponded_labels;
  int icp_iterations = 0;  ///< total over all starts
};

/// Whether the target could be the model's stable pose `pose_slot` (see PlanarRegistration::
/// pruned); always true when params.prune_tolerance_m is 0.
bool PoseCanMatch(const RegistrationTarget& target, const RegistrationModel& model, int pose_slot,
                  const PerceptionParams& params);

/// Registers the model's stable pose `pose_slot` to the target. Deterministic for a seed.
/// A pose that cannot match (PoseCanMatch) is returned pruned, without registration.
PlanarRegistration RegisterPlanar(const RegistrationTarget& target, const RegistrationModel& model,
                                  int pose_slot, const PerceptionParams& params,
                                  std::uint64_t seed);

/// The fitness terms of a given planar pose (used by RegisterPlanar and by tests).
PlanarRegistration EvaluatePlanarPose(const RegistrationTarget& target,
                                      const RegistrationModel& model, int pose_slot,
                                      const PlanarPose& X_TP, const PerceptionParams& params);

/// ICP (the same 3-DoF refinement RegisterPlanar uses) from a given pose `start` of stable pose
/// `pose_slot`, then its fitness: a local refinement, no feature search.
PlanarRegistration RefinePlanar(const RegistrationTarget& target, const RegistrationModel& model,
                                int pose_slot, const PlanarPose& start,
                                const PerceptionParams& params);

}  // namespace vantage::planner
