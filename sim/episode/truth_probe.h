#pragma once
/// @file
/// The truth probe: at every step, after the planner's belief update, the ground-truth
/// hypothesis (the target's true class, the stable pose it rests in, its true X_WO) is weighed
/// with the planner's own weight function (planner::UpdateBelief on that hypothesis alone)
/// against the observation the planner just used, and the belief is searched for the member
/// nearest it. Nothing of this is given to the planner: it measures how the recognizer treats
/// the right answer (which prior vetoes it, how well it fits, whether it is in the belief).

#include <Eigen/Geometry>
#include <functional>
#include <nlohmann/json.hpp>
#include <optional>
#include <string>
#include <vector>

#include "planner/core/hypothesis.h"
#include "planner/core/observation.h"
#include "planner/decision/belief.h"
#include "planner/decision/params.h"
#include "planner/objects/object_database.h"

namespace vantage::sim {

/// What the probe found at one step.
struct TruthProbeStep {
  /// False when the step had no belief update (its scan was not segmented): nothing weighed.
  bool weighed = false;
  /// The truth's weight record: fitness, fitness weight, each prior's count and verdict.
  planner::WeightRecord weight;
  /// The belief member nearest the truth (same class first, then position + rotation modulo
  /// symmetry, rad counted as m × 0.1), alive or not; −1 when the belief is empty.
  int nearest_index = -1;
  double nearest_position_m = 0.0;
  double nearest_rotation_rad = 0.0;
  bool nearest_same_class = false;
  /// Whether any member (alive or at p = 0) lies within the tolerances: the truth was generated.
  bool generated = false;
  /// The rank by p (1 = most probable; ties share the better rank) of the most probable member
  /// with p > 0 within the tolerances, 0 when none: the truth is not in the living belief.
  int rank = 0;
  /// That member's normalised probability (0 when rank is 0).
  double p_normalised = 0.0;
  /// When a prior vetoed the truth: what its witness points really are, counted by kind, and
  /// the first few. Free space: the body the laser hit ("target", "object", "table", "robot",
  /// "floor", "unknown") and the set the planner filed the point in. Visibility (predicted
  /// points nothing explained) and shape (target points off the truth's surface): the body of
  /// the nearest scan point within the visibility radius and its set, or "nothing".
  struct Witnesses {
    std::vector<std::pair<std::string, int>> by_kind;
    std::vector<Eigen::Vector3d> examples_W;  ///< the first few witness points, in W
    std::vector<double> example_behind_m;     ///< free space only
    std::vector<std::string> example_kinds;
  };
  Witnesses free_space, visibility, shape;
};

/// What the sim knows of a scan's points, for the probe's diagnosis.
struct ScanTruth {
  /// The body the laser hit at exactly this scan point ("unknown" when it is none).
  std::function<std::string(const Eigen::Vector3d& p_W)> body_at;
  /// The scan point nearest p_W within radius_m, if any.
  std::function<std::optional<Eigen::Vector3d>(const Eigen::Vector3d& p_W, double radius_m)>
      nearest;
};

/// The tolerances of "the same pose" (the scoring's: 2 cm, 15° modulo the class's symmetry).
struct TruthProbeTolerances {
  double position_m = 0.02;
  double rotation_rad = 0.2617993877991494;
};

/// The index of the stable pose of `object_class` whose tilt is nearest X_WO's (the angle
/// between the world's up seen from O and that pose's), −1 for a class without stable poses.
int NearestStablePose(const planner::ObjectClass& object_class, const Eigen::Isometry3d& X_WO);

/// The ground-truth hypothesis: the class's template, normals and grasps at X_WO, p = 1,
/// no symmetric sector (the pose is exact).
planner::Hypothesis TruthHypothesis(const planner::ObjectClass& object_class, int class_index,
                                    const Eigen::Isometry3d& X_WO);

/// Weighs `truth` against `observation` with the planner's update (params as the planner's)
/// and finds its nearest member in `belief` (the belief after the planner's update).
TruthProbeStep ProbeTruth(const planner::Hypothesis& truth, const planner::ObjectClass& truth_class,
                          const planner::Observation& observation,
                          const std::vector<planner::Hypothesis>& belief,
                          const planner::BeliefParams& params,
                          const TruthProbeTolerances& tolerances = {},
                          const ScanTruth* scan_truth = nullptr);

/// A step that had no belief update: not weighed, only the belief searched.
TruthProbeStep ProbeTruthWithoutUpdate(const planner::Hypothesis& truth,
                                       const planner::ObjectClass& truth_class,
                                       const std::vector<planner::Hypothesis>& belief,
                                       const TruthProbeTolerances& tolerances = {});

/// The step's `truth_probe` object of episode.json.
nlohmann::ordered_json TruthProbeJson(const TruthProbeStep& step);

/// The episode's `truth_probe` summary of episode.json: views weighed, per prior the views that
/// vetoed the truth, the fitness weights (each view's, in step order), whether the truth was
/// ever generated and whether it is in the belief (and its rank) at the last step.
nlohmann::ordered_json TruthProbeSummaryJson(const std::vector<TruthProbeStep>& steps);

}  // namespace vantage::sim
