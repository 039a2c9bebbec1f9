#pragma once
/// @file
/// The planner's perception (paper section V A–D): segmentation of a scan into table, target and
/// obstacles, obstacle primitives, registration of every database class to the target, and the
/// hypotheses that follow. Pure functions: inputs in, results or a status out.

#include <Eigen/Core>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "planner/core/hypothesis.h"
#include "planner/core/observation.h"
#include "planner/core/scan.h"
#include "planner/objects/object_database.h"
#include "planner/perception/params.h"
#include "planner/perception/registration.h"

namespace vantage::planner {

/// Perception drops points with a coordinate (or a sensor origin) farther than this from the
/// frame's origin, in m: no tabletop scene spans 10 km, and the voxel and search grids then
/// stay within exact integer ranges (a point at 1e30 m overflowed a voxel index).
inline constexpr double kMaxCoordinate_m = 1e4;

/// Why perception could not produce what was asked. Never an exception for bad data.
enum class PerceptionStatus {
  kOk,
  kEmptyCloud,  ///< no finite point in the scan
  /// RANSAC found no horizontal plane with enough support, or the one below the target is too
  /// small to be a table (table_min_area_m2)
  kNoTablePlane,
  kNoTargetCluster,  ///< the hint lies outside every cluster above the table
  kTargetTooSmall,   ///< the target cluster has too few points to register
  /// registration found no class below the fitness threshold: no hypothesis (the target is
  /// none of the database's classes, or too little of it is seen)
  kNoCandidateClass,
};

/// Result of Segment().
struct Segmentation {
  PerceptionStatus status = PerceptionStatus::kOk;
  std::string message;        ///< human-readable reason when status != kOk
  int dropped_nonfinite = 0;  ///< NaN/inf points removed from the input (never propagated)
  int dropped_far = 0;        ///< points (or their origins) beyond kMaxCoordinate_m, removed
  Observation observation;    ///< valid when status == kOk
};

/// Result of GenerateHypotheses(): every class's registration fitness, and the hypotheses of the
/// candidate classes (fitness < e_T), each with p = 1/N.
struct HypothesisSet {
  PerceptionStatus status = PerceptionStatus::kOk;
  std::string message;
  std::vector<double> class_fitness_m;  ///< per database class: best fitness over stable poses
  std::vector<Hypothesis> hypotheses;
  std::vector<int> candidate_classes;  ///< class indices with fitness < e_T, ascending
  /// Every (class, stable pose) registration, class-major in database order.
  std::vector<PlanarRegistration> registrations;
};

/// Segments a scan in W (z up) (paper Algorithm 1, step 1):
///  1. drops non-finite points (counted in dropped_nonfinite) and points beyond
///     kMaxCoordinate_m (dropped_far), voxel-filters (voxel_m);
///  2. the table: sequential RANSAC for up to four planes whose normal is within
///     table_max_tilt_deg of +z; of those with enough support (table_min_points and a tenth of
///     the largest) lying below the hint, the highest; its inliers connected to the hint's
///     footprint, refined by least squares;
///  3. object points: min_height_m..max_height_m above it and inside the table inliers'
///     convex hull (grown by table_hull_margin_m);
///  4. clusters: Euclidean (cluster_tolerance_m), with links across concave creases cut
///     (concave_cut_deg) so touching objects come apart, small fragments merged back
///     (merge_fraction), clusters under min_cluster_points dropped as noise;
///  5. the target = the cluster nearest the hint; every other cluster gets a primitive.
/// Status kEmptyCloud, kNoTablePlane, kNoTargetCluster or kTargetTooSmall instead of a crash.
Segmentation Segment(const Scan& scan, const Eigen::Vector3d& hint_W,
                     const PerceptionParams& params);

/// Oracle segmentation (for ablations): per scan point a label, 1 = the target, k ≥ 2 = the
/// obstacle k, 0 = unlabelled (clustered as in Segment if above the table), −1 = ignore (the
/// robot, say). The table is still found by RANSAC (among the points labelled 0; no hint is
/// needed: the highest well-supported horizontal plane below the target). Non-finite points
/// are dropped as in Segment. `object_label.size()` must equal `scan.p_W.size()`.
/// @throws std::invalid_argument when the sizes differ.
Segmentation SegmentWithLabels(const Scan& scan, const std::vector<int>& object_label,
                               const PerceptionParams& params);

/// Every class prepared for registration (model FPFH, per-pose search grids): do this once per
/// database and parameter set, then call the four-argument GenerateHypotheses per view.
struct PreparedDatabase {
  std::vector<RegistrationModel> models;  ///< one per class, in database order
};
PreparedDatabase PrepareDatabase(const std::vector<ObjectClass>& classes,
                                 const PerceptionParams& params);
PreparedDatabase PrepareDatabase(const ObjectDatabase& database, const PerceptionParams& params);

/// Registration and hypothesis generation (paper V-A, V-C): every class, every stable pose,
/// registered in x, y, yaw to the observation's target; classes with fitness < e_T
/// (fitness_threshold_m) are candidates; for each of their stable poses below e_T, if the
/// template points that have a correspondence all carry one symmetric label, j poses spread
/// about that axis (symmetric_poses for a body of revolution, `order` for n-fold), else one.
/// Every hypothesis gets p = 1/N. Status kTargetTooSmall when the target has fewer than
/// min_target_points after the registration voxel filter. Status kNoCandidateClass (and no
/// hypotheses) when no class is a candidate. Runs on `threads` workers; the
/// result does not depend on the thread count.
HypothesisSet GenerateHypotheses(const Observation& observation,
                                 const std::vector<ObjectClass>& classes,
                                 const PreparedDatabase& prepared, const PerceptionParams& params);
HypothesisSet GenerateHypotheses(const Observation& observation, const ObjectDatabase& database,
                                 const PreparedDatabase& prepared, const PerceptionParams& params);
/// Prepares the database and generates the hypotheses (slower: prepares the models each call).
HypothesisSet GenerateHypotheses(const Observation& observation, const ObjectDatabase& database,
                                 const PerceptionParams& params);

/// For clouds in a sensor frame C (z forward, y down, say): the frame W with z along the
/// dominant plane's normal (towards the sensor), origin on that plane below the sensor, x along
/// the sensor's view direction projected onto the plane. With `up_C` given, only planes whose
/// normal is within table_max_tilt_deg of it are considered; of those, the one with the most
/// inliers (counted on the sensor's own sampling, so the near table outweighs a far wall).
/// Non-finite points are skipped.
struct UpFrame {
  PerceptionStatus status = PerceptionStatus::kOk;
  std::string message;
  Eigen::Isometry3d X_WC = Eigen::Isometry3d::Identity();
  Eigen::Vector4d plane_C = Eigen::Vector4d::Zero();  ///< (n, d) in C, n towards the sensor
  int inliers = 0;
};
UpFrame EstimateUpFrame(const std::vector<Eigen::Vector3d>& p_C,
                        const Eigen::Vector3d& sensor_origin_C,
                        const std::optional<Eigen::Vector3d>& up_C, const PerceptionParams& params);

/// Short name of a status ("ok", "empty_cloud", ...), for reports.
std::string_view ToString(PerceptionStatus status);

}  // namespace vantage::planner
