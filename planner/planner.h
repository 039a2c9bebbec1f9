#pragma once
/// @file
/// The planner's one entrance for a closed loop. A harness (the sim's episode, a ROS node, the
/// Python bindings) loads the parameters once (LoadPlannerParams), applies what the run decides
/// (ApplyRunSettings: threads, seed, observation budget, ablations), builds a Recognizer on the
/// real perception (MakeRecognizer), steps it with scans, and turns its records into JSON
/// (record_json.h). Adding a planner parameter touches only the planner.

#include <Eigen/Core>
#include <cstdint>
#include <filesystem>
#include <memory>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "planner/core/pose.h"
#include "planner/core/scan.h"
#include "planner/decision/actions.h"
#include "planner/decision/params.h"
#include "planner/decision/params_yaml.h"
#include "planner/decision/policy.h"
#include "planner/decision/recognizer.h"
#include "planner/objects/object_database.h"
#include "planner/objects/pose_distance.h"
#include "planner/perception/params.h"
#include "planner/perception/preparation_cache.h"

namespace vantage::planner {

/// Everything the planner is tuned by: one YAML file's `perception:` and `decision:` sections.
struct PlannerParams {
  PerceptionParams perception;
  DecisionParams decision;
};

/// Reads `file` once (no file: the defaults). @throws std::runtime_error naming the file (and
/// the dotted field) for a missing file, bad YAML, an unknown section or field, a bad value.
PlannerParams LoadPlannerParams(const std::optional<std::filesystem::path>& file);

/// The studies' switches. Strings only at the edges (ToString, ParseAblation).
enum class Ablation {
  kOracleSegmentation,  ///< segmentation from the simulator's per-point labels
  kNoPriors,            ///< eq. 14 off (no collision or visibility penalties)
  kNoSymmetry,          ///< one pose per registration, none spread about a symmetry axis
};
std::string_view ToString(Ablation ablation);
/// "oracle-segmentation", "no-priors" or "no-symmetry". @throws std::runtime_error naming the
/// known ones for any other name.
Ablation ParseAblation(std::string_view name);
/// The names ParseAblation knows, in enum order.
std::vector<std::string> AblationNames();

/// What a run decides, as opposed to the tuning in the file.
struct RunSettings {
  int threads = 2;           ///< registration and action selection; never in outputs
  std::uint64_t seed = 0;    ///< the policies' generator
  int max_observations = 0;  ///< 0: the decision parameters' budget
  std::vector<Ablation> ablations;
  bool Has(Ablation a) const;
};

/// `params` with `settings` applied: threads (both halves), seed, budget, no-priors (belief
/// priors off) and no-symmetry (one symmetric pose).
PlannerParams ApplyRunSettings(PlannerParams params, const RunSettings& settings);

/// MakePolicy(name). @throws std::runtime_error naming the known policies for another name.
std::unique_ptr<Policy> MakeNamedPolicy(std::string_view name);

/// What the planner is told about the robot and the user beside the scans.
struct RecognizerSetup {
  Eigen::Vector3d hint_W = Eigen::Vector3d::Zero();  ///< the user's click on the target
  SensorRigParams rig;                               ///< the laser's mounting, from the robot
  /// The oracle-segmentation ablation: per point of the scan being stepped its label (see
  /// SegmentWithLabels), kept current by the caller and outliving the recognizer; null: the
  /// planner segments the scan itself.
  const std::vector<int>* oracle_labels = nullptr;
};

/// A Recognizer on the real perception (MakePerceptionFunctions over `preparations`, which
/// prepares the database at the first registration if nobody did before), with
/// `params.decision` and `setup.rig`. `database` and `preparations` must outlive it.
/// @throws std::invalid_argument as the Recognizer's constructor does.
std::unique_ptr<Recognizer> MakeRecognizer(const ObjectDatabase& database,
                                           PreparationCache& preparations,
                                           const PlannerParams& params,
                                           std::unique_ptr<Policy> policy,
                                           const RecognizerSetup& setup);

}  // namespace vantage::planner
