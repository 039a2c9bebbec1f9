#pragma once
/// @file
/// Every tuning parameter of the planner's perception in one struct, with its unit and the
/// reason for its default. Loadable from YAML (a flat map of the field names below; fields not
/// given keep their default). README.md ("Perception parameters") explains the defaults.

#include <filesystem>
#include <string>

namespace vantage::planner {

struct PerceptionParams {
  // --- input and table -------------------------------------------------------------------
  /// Voxel size for the input cloud (centroid per voxel); 0 keeps every point. 4 mm keeps the
  /// shape of 4 cm-radius objects while bounding the cost of a 300k-point camera frame.
  double voxel_m = 0.004;
  /// RANSAC inlier distance for the table plane. 1 cm matches a stereo/RGB-D sensor's noise at
  /// 1 m; the plane is then refined by least squares on the inliers.
  double table_distance_m = 0.01;
  int table_ransac_iterations = 400;
  /// The table's normal must lie within this angle of W's +z.
  double table_max_tilt_deg = 20.0;
  /// Fewest inliers for a plane to count as the table.
  int table_min_points = 200;
  /// Points between these heights above the table belong to objects. The lower bound sits just
  /// above the table's noise band (table_distance_m) so the plane does not leak into clusters.
  double min_height_m = 0.01;
  double max_height_m = 0.5;
  /// An object point must project inside the table inliers' convex hull grown by this margin.
  double table_hull_margin_m = 0.02;
  /// The table's part under the hint must cover at least this area (its inliers' convex hull
  /// in the plane), else the status is no_table_plane: an isolated object's cloud (a milk
  /// carton cut out of a scene) has planes too, and its largest face (0.009 m² in PCL's
  /// milk.pcd) was taken for the table. 0.04 m² is a 20 cm square; a laser's view of a 1 m
  /// table shows > 0.3 m². 0 disables the check.
  double table_min_area_m2 = 0.04;

  // --- clustering ------------------------------------------------------------------------
  /// Euclidean clustering link distance: 4 voxels, so a sparse laser row still links and a
  /// target whose visible surface an obstacle's shadow cuts into strips stays one cluster (a
  /// mug behind a pitcher's handle came apart at 12 mm: a 13.8 mm gap, measured). Touching
  /// objects are kept apart by the concave cuts and the footprint split, not by this.
  double cluster_tolerance_m = 0.016;
  /// Radius for point normals (PCA of the neighbours), used by clustering, primitives, FPFH.
  double normal_radius_m = 0.015;
  /// Touching objects: a link between neighbours i, j is cut when it is concave,
  /// (n_i − n_j)·(p_i − p_j) < 0, and the normals differ by more than this angle (the crease
  /// where two convex objects meet is concave; an object's own edges are convex).
  double concave_cut_deg = 50.0;
  /// ... or when it is concave and either end lies on a crease: surface variation
  /// λ0/(λ0+λ1+λ2) of its PCA neighbourhood above this (a plane gives 0, a 90° crease ~0.1).
  /// 0.25, above range noise: with σ = 5 mm (the PR2 laser) a plane already reads ~0.15–0.18
  /// over the normal radius, and at the former 0.03 nearly every concave-by-noise link was cut
  /// (a pot, a cup behind a mug, a pitcher came apart on laser scans; README, segmentation).
  double crease_variation = 0.25;
  /// A fragment cut off that way is merged back into the neighbour it touches most when it has
  /// fewer points than this fraction of that neighbour (a mug's handle, a bowl's inner lip).
  double merge_fraction = 0.25;
  /// Touching objects whose tops meet (coplanar, so no concave crease) are split where their
  /// table-plane footprint narrows: in the footprint's distance transform, a basin whose peak
  /// stands this much above the neck where it meets another is an object of its own (a
  /// handle's or a box ridge's bumps stand lower and merge). 0 disables the split.
  double footprint_saddle_m = 0.006;
  /// ... and only a basin whose peak (the largest distance from its footprint's edge) reaches
  /// this stands as an object: a container's near wall (a thin arc beside the shadow it casts
  /// into its own inside), a rim or a handle is thinner and merges into the basin it meets.
  double footprint_min_core_m = 0.025;
  /// ... and a basin covering less than this share of its footprint's convex hull joins the
  /// basin it borders most (a container's near wall and handle that an occluder's shadow cut
  /// off from the rest; solid footprints, such as two objects side by side, stay). 0: off.
  double footprint_min_solidity = 0.55;
  /// Clusters with fewer points are dropped as noise.
  int min_cluster_points = 20;
  /// The hint must lie within this distance of the target cluster's nearest point, or of its
  /// footprint on the table (a hint over a pan's centre is inside its footprint).
  double hint_max_distance_m = 0.05;
  /// A target with fewer (registration-voxel) points cannot be registered reliably.
  int min_target_points = 30;

  // --- obstacle primitives ---------------------------------------------------------------
  double primitive_distance_m = 0.006;  ///< RANSAC inlier distance to the surface
  double primitive_normal_deg = 30.0;   ///< inlier normal must agree within this angle
  /// A sphere or cylinder wins when at least this share of the cluster are inliers; else box.
  double primitive_min_inlier_fraction = 0.7;
  int primitive_iterations = 400;
  double primitive_min_radius_m = 0.01;
  double primitive_max_radius_m = 0.25;
  /// A cylinder's axis must be within this angle of the table normal. The slab z_min..z_max
  /// bounds only an upright cylinder: a tilted one fitted to a small fragment (a handle seen
  /// alone) reached far beyond its points and hid the target in every prediction.
  double primitive_max_axis_tilt_deg = 20.0;
  /// A sphere or cylinder may not be wider than this times the cluster's footprint (the long
  /// side of its minimum-area rectangle): a seen arc of under ~85° cannot pin a radius down,
  /// and a 22-point handle fragment fitted as a 10 cm sphere swallowed the mug it belonged
  /// to. 0 disables the bound.
  double primitive_max_radius_per_width = 0.75;

  // --- registration (FPFH + SAC-IA + ICP in x, y, yaw) -----------------------------------
  /// Voxel size of model and target for features and ICP.
  double registration_voxel_m = 0.005;
  double fpfh_radius_m = 0.03;  ///< FPFH support radius (2× the normal radius, as usual)
  /// A model point may correspond to a target point only at the same height above the table
  /// (a planar motion keeps heights) within this tolerance, and with a normal whose vertical
  /// component (also kept by a yaw) agrees within normal_z_tolerance.
  double height_tolerance_m = 0.012;
  double normal_z_tolerance = 0.35;
  /// Stable poses whose template is lower than the target's top, or whose footprint is
  /// narrower than the target's, by more than this are not registered (a planar motion keeps
  /// both; occlusion only shrinks the view). 0 registers every pose. Range noise widens the
  /// seen footprint (σ = 5 mm on both sides): paper scene 1's upright mug, seen from the
  /// start view, spans 102 mm against the 82 mm body, and at 20 mm the cup was pruned.
  double prune_tolerance_m = 0.03;
  int feature_neighbours = 5;  ///< SAC-IA draws each correspondence from this many best
  int sac_iterations = 800;
  double sac_min_sample_distance_m = 0.02;  ///< the two sampled target points are this far apart
  int sac_eval_points = 120;                ///< target points used to score a SAC-IA sample
  int icp_starts = 8;                       ///< distinct SAC-IA results refined by ICP
  int icp_iterations = 30;
  int icp_max_points = 300;          ///< ICP uses an evenly strided subset of the target this large
  double icp_max_distance_m = 0.02;  ///< correspondence gate, halved for a second ICP pass
  double icp_tolerance_m = 1e-4;     ///< stop when the pose moves less than this (0.1 mm)
  /// Fitness e = mean over target points of min(distance to the nearest model point, cap).
  double fitness_cap_m = 0.02;
  /// e_T: a class is a candidate when its fitness is below this (paper eq. 13). 8 mm: on the
  /// PR2 laser's scans (σ = 5 mm) true fits measured 2.7–6.9 mm (tests/sim/perception); on
  /// 1 mm-noise views they are 1–3 mm.
  double fitness_threshold_m = 0.008;
  /// A template point "has a correspondence" when it is a target point's nearest model point
  /// within this distance (for symmetry labels).
  double correspondence_distance_m = 0.008;
  /// ... and a label counts as corresponded when at least this share of the corresponded
  /// target points (and at least 3) land on it. 5 %: on the PR2 laser's scan of paper scene 1
  /// (handle hidden) 2 % let noise at the body's edge claim the handle, so the upright mug got
  /// one hypothesis 166° off instead of 8 about its axis.
  double label_min_share = 0.05;
  /// j: poses spread about a body-of-revolution axis when the pose about it is undetermined.
  int symmetric_poses = 8;
  int threads = 2;         ///< worker threads for registration (results do not depend on it)
  unsigned long seed = 1;  ///< seeds every random choice, combined with class/pose indices
};

/// Parses a YAML map of PerceptionParams fields. @throws std::runtime_error naming `origin`
/// and the field for an unknown field or a value of the wrong type or range.
PerceptionParams PerceptionParamsFromYaml(const std::string& yaml_text,
                                          const std::string& origin = "<string>");

/// Reads PerceptionParamsFromYaml from a file. @throws std::runtime_error naming the file.
PerceptionParams LoadPerceptionParams(const std::filesystem::path& path);

/// The parameters as a YAML map (every field), which PerceptionParamsFromYaml reads back.
std::string ToYaml(const PerceptionParams& params);

}  // namespace vantage::planner
