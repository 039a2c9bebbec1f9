#pragma once
/// @file
/// Every tuning number of the decision step (paper Algorithm 1, steps 3–5) in one place, with
/// the defaults the README justifies. Lengths in m, angles in rad. `Validate` checks them.

#include <Eigen/Core>
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "planner/decision/target_tracking.h"

namespace vantage::planner {

/// Where the tilting laser is for a view pose (θ, h), without knowing the simulator.
///
/// The base stands on a circle of radius `base_circle_radius_m` around the table centre at
/// angle θ: p_WB = table_center + r·(cos θ, sin θ) (at floor height), and faces the centre
/// (base +x axis = −(cos θ, sin θ)). The laser_tilt_link is `laser_forward_m` ahead of the base
/// centre along base +x and `laser_lateral_m` along base +y, at floor height
/// `laser_height_m + h` (PR2 facts: 0.0489 m and 1.0477 m with the torso down).
struct SensorRigParams {
  Eigen::Vector2d table_center_xy_W = Eigen::Vector2d::Zero();  ///< W origin is under it
  double base_circle_radius_m = 1.0;
  double laser_forward_m = 0.0489;
  double laser_lateral_m = 0.0;
  double laser_height_m = 1.0477;
};

/// What the belief update weighs (paper eq. 13–14) and how a hypothesis' observation is
/// predicted (self-occlusion by its own surface, virtual occlusion by the primitives).
struct BeliefParams {
  double fitness_threshold_m = 0.015;  ///< e_T of eq. 13
  /// Per-point dead band of the fitness error e: a correspondence distance d counts as
  /// max(d − tolerance, 0). A correct hypothesis still shows the sensor's range noise (σ = 5 mm
  /// for the simulated laser: |d| up to ~2σ) and the template's sampling spacing, so without it
  /// the true state's weight is ~0.5 per observation and f reaches Q by attrition, not evidence.
  double fitness_tolerance_m = 0.008;
  double max_correspondence_m = 0.03;       ///< per-point distances are clamped at this
  double prior_penalty = 0.05;              ///< ε_p of eq. 14, in (0, 1]
  bool use_priors = true;                   ///< false: eq. 14 off (the no-priors ablation)
  double max_incidence_rad = 1.3089969;     ///< 75°: points seen more obliquely are not predicted
  double min_splat_m = 0.004;               ///< lower bound of the z-buffer cell size
  double splat_spacing_factor = 1.0;        ///< z-buffer cell = factor × template point spacing
  double depth_tolerance_m = 0.005;         ///< base depth slack of the self-occlusion test
  double occlusion_start_offset_m = 0.002;  ///< rays to the sensor start this far off the surface
  /// Observed table points count as observed surface where a hypothesis predicts one: they
  /// explain predicted-visible points for the visibility prior (b) and are matched by the
  /// fitness' predicted → observed direction. The inner bottom of a cup, bowl, pan or pot lies
  /// a few mm above the table, inside the table band, so segmentation files it as table; without
  /// this the true pose of an open container seen from above lost points to "nothing seen
  /// there" (the truth probe: 42 % of a frying pan's predicted points, 7–9 % of a cup's).
  /// false: only target and obstacle points explain (the earlier rule).
  bool table_explains = true;
  // (a) collision: observed obstacle points deeper than the margin inside φ.
  double collision_margin_m = 0.01;
  int collision_min_points = 5;
  // (b) visibility: predicted-visible points with no observed point within the radius.
  double visibility_radius_m = 0.015;
  double visibility_max_fraction = 0.05;
  int visibility_min_points = 6;
  // (c) free space: table / obstacle points observed through φ's body.
  double free_space_margin_m = 0.02;
  int free_space_min_points = 10;
  /// A hypothesis that is one of j symmetric poses (Hypothesis::sector_rad > 0) stands for its
  /// sector of rotations: when a prior is violated at its pose, the priors are also checked at
  /// ± a quarter of the sector about its axis and the fewest violations count (the fitness
  /// stays the pose's own). With j = 8 a mug whose yaw fell 17° between two poses had both
  /// vetoed by the free-space prior (the handle of either lay where the laser saw through).
  bool sector_priors = true;
};

/// The discrete actions: view poses on a grid of base angles around the start angle and torso
/// heights (paper section III-A and VI: base steps of 0.2 rad, a few torso levels).
struct ActionGridParams {
  double base_step_rad = 0.2;
  int base_steps_each_side = 6;  ///< angles θ_0 + k·step for k = −n..n
  std::vector<double> torso_levels_m = {0.0, 0.1, 0.2, 0.3};
  double torso_min_m = 0.0;  ///< PR2 torso_lift_joint limits
  double torso_max_m = 0.33;
};

/// c(a) = c_θ|Δθ| + c_h|Δh| + c_0 (paper eq. 10). Unitless weights; pass seconds if you like.
struct CostParams {
  double c_theta_per_rad = 1.0;
  double c_h_per_m = 2.0;
  double c_0 = 1.0;
};

/// Grasp filtering: the gripper as boxes in G, clearance to the table, a reach height band.
struct GraspParams {
  double reach_z_min_m = 0.55;  ///< the PR2 arm's comfortable band for X_WG's origin height
  double reach_z_max_m = 1.35;
  double table_clearance_m = 0.005;
  double max_approach_up = 0.3;    ///< reject approaches (G +x) with a z component above this
  int obstacle_max_points = 2;     ///< obstacle points tolerated inside the gripper boxes
  double share_position_m = 0.01;  ///< grasp-share rule: two grasps are "the same" within these
  double share_angle_rad = 0.1745;
};

enum class TerminationRule {
  kUtility,     ///< f ≥ Q (paper Algorithm 1 line 24)
  kGraspShare,  ///< one feasible grasp serves hypotheses holding ≥ Q of the normalised mass
  /// f ≥ Q, and the hypotheses whose pose agrees with the MAP's (same class, within
  /// agreement_position_m and agreement_angle_rad modulo the class's symmetry) hold ≥ Q of the
  /// normalised mass. f = 1 − M alone fires as soon as enough hypotheses are pruned, however
  /// spread the survivors are: with ~140 hypotheses from 4–7 candidate classes, the priors of
  /// the first view alone took f past 0.9 in paper scenes 1–3 while cup and mug still tied.
  kUtilityAndAgreement,
  /// The belief is certain: the hypotheses whose pose agrees with the MAP's (as for
  /// kUtilityAndAgreement) hold ≥ Q of the normalised mass, and the MAP explained this step's
  /// observation (no prior violated, fitness weight ≥ certain_min_fitness_weight); f is not
  /// asked. f = 1 − M measures pruned mass, not certainty: a belief of one class's symmetric
  /// copies that all fit never loses mass (real weights stay near 1), so f stays near 0 while
  /// the pose is known.
  kAgreement,
};

/// What greedy does when no candidate view has Δ_f > min_gain while the belief is unresolved
/// and budget remains.
enum class ZeroGainFallback {
  kGiveUp,  ///< GiveUp(nothing_informative) (the paper's greedy)
  /// The view farthest in base angle from every observed view per unit cost (ties: the lower
  /// candidate index): Δ_f = 0 comes from a model in which a hypothesis predicts its own
  /// observation perfectly, which the real weights (≈ 0.9) never do, so it says nothing about
  /// whether a new side of the object would tell the hypotheses apart.
  kExplore,
};

struct DecisionParams {
  SensorRigParams rig;
  BeliefParams belief;
  ActionGridParams grid;
  CostParams cost;
  GraspParams grasp;
  TargetTrackingParams tracking;
  TerminationRule termination = TerminationRule::kAgreement;
  /// kAgreement: the MAP's fitness weight in this step's update must be at least this.
  double certain_min_fitness_weight = 0.5;
  ZeroGainFallback zero_gain_fallback = ZeroGainFallback::kExplore;
  double agreement_position_m = 0.02;         ///< kUtilityAndAgreement: the scoring tolerances
  double agreement_angle_rad = 0.2617993878;  ///< 15°
  double utility_threshold = 0.9;             ///< Q, in (0, 1)
  int max_observations = 10;                  ///< budget on scans, including the first
  double min_gain = 1e-9;  ///< actions with Δ_f at or below this are not informative
  /// Δ_f leaves out hypotheses whose p is below this fraction of the most probable one's: a
  /// hypothesis adds at most its own mass to Δ_f, and pricing every pair costs O(H²). Two
  /// prior penalties (ε_p² = 0.0025) put a hypothesis below the default. 0 keeps every one.
  double gain_min_relative_p = 0.01;
  /// Δ_f compares hypotheses on every k-th template point, at most this many per hypothesis
  /// (the belief update always uses all of them). 0 keeps every point: the default, because
  /// 500 changed which view the mug-vs-cup test chose (the thinned z-buffer is coarser).
  int utility_max_points = 0;
  /// Δ_f averages the pairwise distances between predicted clouds over every k-th template
  /// point of a hypothesis, at most this many (the visibility masks, z-buffers and the points
  /// searched keep all of them): the model's cost falls with it (O(H²·P) neighbour lists).
  /// 0 averages over every point.
  int utility_query_points = 600;
  /// Before grasping, refine the most probable hypothesis' pose by ICP (x, y, yaw) against
  /// the target points of every scan (planner/perception/refine.h); kept only when it lowers
  /// the fitness and stays within these bounds (a larger jump is another hypothesis).
  bool refine_map_pose = true;
  /// Every later step refines each living hypothesis (p ≥ gain_min_relative_p of the most
  /// probable) by ICP against the target points of every scan so far, within track_max_move_m
  /// and track_max_turn_rad of its pose at birth (planner/perception/track.h). false: the
  /// hypotheses stay where the first scan put them.
  bool track_hypotheses = true;
  double track_max_move_m = 0.03;
  double track_max_turn_rad = 0.35;
  /// Births: at a later step, when no living hypothesis explains the update's observation well
  /// (the best fitness weight is below birth_fitness_weight, or every p is 0), the database is
  /// registered again against the target points of every scan so far, and each new hypothesis
  /// that agrees with no living one (agreement_position_m, agreement_angle_rad) joins the
  /// belief with the mean p of the living ones (1/N of the newborns when none lives), then is
  /// weighed against this observation like the rest. A fragment that became a whole object, or
  /// a class that fits far better than anything in the belief, gets its hypotheses instead of
  /// the belief emptying.
  bool births = true;
  double birth_fitness_weight = 0.5;
  double refine_max_move_m = 0.03;
  double refine_max_turn_rad = 0.5;
  int num_threads = 2;     ///< action selection threads; results do not depend on it
  std::uint64_t seed = 0;  ///< the random policy's generator seed
  /// BFS and random records also carry Δ_f per action. Off by default: neither policy reads it,
  /// and computing it costs them as much as greedy's whole decision (BFS episodes ran 2× longer).
  bool record_gains_for_all_policies = false;
};

/// The first invalid field ("utility_threshold = 1.5 is outside (0, 1)"), or nullopt.
std::optional<std::string> Validate(const DecisionParams& params);

}  // namespace vantage::planner
