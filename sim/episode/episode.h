#pragma once
/// @file
/// One closed-loop episode: build and settle the world, place the PR2 at the start view, sweep
/// the laser, hand the scan to the planner's Recognizer, drive the base and torso where it says,
/// sweep again, until it grasps, gives up or runs out of observations; then score the outcome
/// against ground truth. Only planner::Scan crosses to the planner (except under the explicit
/// oracle-segmentation ablation); ground truth stays here.
///
/// RunEpisode runs it whole. Episode is the same loop in stages a caller drives one step at a
/// time (Reset, Step, Done, Result), choosing the views itself if it likes.

#include <chrono>
#include <filesystem>
#include <functional>
#include <iosfwd>
#include <limits>
#include <memory>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "planner/core/hypothesis.h"
#include "planner/decision/recognizer.h"
#include "planner/decision/record_json.h"
#include "planner/planner.h"
#include "sim/episode/grasp_check.h"
#include "sim/episode/truth_probe.h"
#include "sim/laser/laser.h"
#include "sim/robot/pr2.h"
#include "sim/world/object_catalog.h"
#include "sim/world/scene.h"
#include "sim/world/scene_generator.h"
#include "sim/world/world.h"

namespace vantage::sim {

class SnapshotRenderer;

/// Version 2 added `result.recognized`, `result.success`, `result.recognition` and
/// `scene_generation`; version 3 added `truth_probe` (the true hypothesis weighed at every step,
/// never given to the planner), each step's `truth` and `tracking` records and the termination
/// rule `agreement`/`certain`; readers of older files take those as unknown.
inline constexpr const char* kEpisodeSchema = "vantage.episode/3";

/// The planner's cache of database preparations (planner/perception/preparation_cache.h).
using PreparationCache = planner::PreparationCache;

struct EpisodeOptions {
  std::string scene_name = "scene";  ///< for records and the default output directory
  std::string policy = "greedy";     ///< planner::PolicyNames()
  std::optional<std::filesystem::path> params_file;  ///< YAML: `perception:` and `decision:`
  /// The planner parameters already loaded (planner::LoadPlannerParams(params_file)), so that
  /// the file is read once; when set, params_file is not read.
  std::optional<planner::PlannerParams> params;
  /// Makes the policy instead of `policy` by name when set (a policy written elsewhere, e.g.
  /// in Python); its name() is recorded.
  std::function<std::unique_ptr<planner::Policy>()> make_policy;
  /// Where episode.json (and the rest) go; must be writable. Empty: nothing is written (the
  /// record is Episode::record()).
  std::filesystem::path out_dir;
  bool snapshots = false;    ///< step_K.png per observation
  bool clouds = false;       ///< step_K.pcd per observation
  int max_observations = 0;  ///< 0: the decision parameters' default
  /// The studies' switches (planner::ParseAblation at the command line); each is recorded by
  /// name in episode.json's inputs.
  std::vector<planner::Ablation> ablations;
  int threads = 2;  ///< laser, registration, action selection; never in outputs
  std::string laser_preset = "pr2";
  int snapshot_width_px = 640;
  int snapshot_height_px = 480;
  /// Simulated seconds the world may take to settle before "did not settle" (0: the world's
  /// default, WorldOptions::settle_timeout_s).
  double settle_timeout_s = 0.0;
  /// Shared across episodes when set (a campaign's parent fills it before forking workers);
  /// otherwise the episode prepares the database itself. Never changes the outputs.
  PreparationCache* preparations = nullptr;
  /// The catalog built from the episode's database, when the caller already has one (saves
  /// loading every class's mesh again); must be ObjectCatalog::FromDatabase(database).
  const ObjectCatalog* catalog = nullptr;
  /// How a generated scene was found (GenerateScene's draws and rejections), recorded in
  /// episode.json's `scene_generation`; none (null there) for a scene file.
  std::optional<SceneRejections> scene_generation;
};

/// The perception parameters an episode with these options uses (the params file's
/// `perception:` section, threads and ablations applied), e.g. to warm a PreparationCache.
/// @throws std::runtime_error for a params file that does not load.
planner::PerceptionParams EpisodePerceptionParams(const EpisodeOptions& options);

/// The decision parameters of the params file in `options` (defaults without one), e.g. the
/// action grid a scene generator keeps free of objects. @throws std::runtime_error for a
/// params file that does not load.
planner::DecisionParams EpisodeDecisionParams(const EpisodeOptions& options);

/// A RandomSceneSpec::target_condition for fair campaigns: a target is accepted only when an
/// oracle that knew its pose could grasp it (FeasibleTrueGrasps at its settled pose, with the
/// reach band of the decision parameters in `options.params_file`, is not empty); otherwise the
/// answer names the class and why. @throws std::runtime_error for a params file that does not
/// load; the condition itself throws for a target of a class the database lacks.
std::function<std::string(const World&, const std::string&)> GraspableTargetCondition(
    const planner::ObjectDatabase& database, const Pr2Model& pr2, const EpisodeOptions& options);

/// How an episode ended, scored against ground truth.
enum class Outcome {
  kSuccess,          ///< right class, pose within tolerance, the grasp feasible
  kWrongClass,       ///< grasped as another class
  kWrongPose,        ///< right class, pose off by more than ScoringParams' tolerances
  kInfeasibleGrasp,  ///< right class and pose, but the gripper collides or misses the target
  kGaveUp,           ///< the planner gave up, or the sim refused a move
  kBudgetExhausted,  ///< max_observations scans without reaching the threshold
};
/// success | wrong_class | wrong_pose | infeasible_grasp | gave_up | budget_exhausted (as
/// episode.json's result.outcome; a campaign adds `error` for an episode that failed to run).
std::string_view ToString(Outcome outcome);

/// The stable category of an episode's reason (no numbers in it): what campaigns group
/// failures by.
enum class ReasonKind {
  kNone,                 ///< a success gives no reason
  kMoveRefused,          ///< the sim refused a move (outcome gave_up)
  kGaveUp,               ///< the planner gave up: its GiveUpReason is the kind's name
  kWrongClass,           ///< outcome wrong_class
  kPosition,             ///< wrong_pose: the position is off
  kRotation,             ///< wrong_pose: the rotation is off
  kPositionAndRotation,  ///< wrong_pose: both are off
  kNoFingerContact,      ///< infeasible_grasp: a finger touches nothing
  kGripperCollision,     ///< infeasible_grasp: the gripper collides
};
/// As episode.json's result.reason_kind: "" | move_refused | the planner's give-up reason
/// (planner::ToString(give_up), for kGaveUp) | wrong_class | position | rotation |
/// position_and_rotation | no_finger_contact | gripper_collision.
std::string ToString(ReasonKind kind, planner::GiveUpReason give_up);

/// What the caller prints and a campaign reads (the full story is in episode.json).
struct EpisodeSummary {
  Outcome outcome = Outcome::kGaveUp;
  std::string reason;  ///< why, for every outcome but success
  int observations = 0;
  double cost = 0.0;
  double robot_time_s = 0.0;
  std::filesystem::path episode_json;
};

/// Scoring tolerances (defaults from the episodes issue).
struct ScoringParams {
  double max_translation_error_m = 0.02;
  double max_yaw_error_rad = 0.2617993877991494;  ///< 15°
};

/// Rotation error between a chosen and the true object orientation, modulo the class's
/// symmetry: for a class whose every label is a body of revolution about O's z axis only the
/// tilt between the z axes counts; n-fold symmetry takes the best of the n rotations.
double RotationErrorModuloSymmetry(const planner::ObjectClass& object_class,
                                   const Eigen::Matrix3d& R_W_true,
                                   const Eigen::Matrix3d& R_W_chosen);

/// What the planner believed the target was when it stopped.
struct PoseEstimate {
  std::string source;  ///< "grasp" (the pose it grasped) or "belief" (its most probable hypothesis)
  std::string class_name;
  Eigen::Isometry3d X_WO = Eigen::Isometry3d::Identity();
};

/// The planner's estimate at stop: the class and pose it grasped (its most probable hypothesis,
/// refined against every scan) when it grasped; otherwise the most probable hypothesis of its
/// final belief (planner::MostProbable), whatever made it stop; none when every hypothesis has
/// probability 0 (or there are none).
std::optional<PoseEstimate> EstimateAtStop(const planner::Decision& decision,
                                           const std::vector<planner::Hypothesis>& belief);

/// The `recognized` metric: the estimate at stop has the target's class and lies within the
/// scoring tolerances of its true pose, modulo the class's symmetry (the grasp need not exist).
struct Recognition {
  bool recognized = false;
  std::string source = "none";  ///< PoseEstimate::source, or "none" without an estimate
  std::string class_name;       ///< the estimate's class ("" without one)
  bool class_right = false;
  /// Of the estimate against the truth, when the class is right (else NaN).
  double translation_error_m = std::numeric_limits<double>::quiet_NaN();
  double rotation_error_rad = std::numeric_limits<double>::quiet_NaN();
};

/// Scores an estimate against the true class (its symmetry) and pose X_WO_true.
Recognition ScoreRecognition(const planner::ObjectClass& truth_class,
                             const Eigen::Isometry3d& X_WO_true,
                             const std::optional<PoseEstimate>& estimate,
                             const ScoringParams& tolerances = {});

/// One episode in stages, for a caller that drives the loop itself:
///
///     Episode episode(scene, options, database, pr2, log);
///     episode.Reset();                      // world set-up, first sweep, first observation
///     while (!episode.Done()) episode.Step();  // or Step(view) with a view of candidates()
///     EpisodeSummary summary = episode.Result();  // scoring, writing
///
/// Each Step chooses a view (the planner's policy, or the caller's), drives there, sweeps and
/// observes; it stops at a grasp, a give-up or a move the sim refuses. What a policy may use is
/// here (candidates, the recognizer's belief and visited views, the latest scan), never the
/// ground truth.
class Episode {
 public:
  /// Checks the inputs, loads the planner parameters (once), starts the database preparation.
  /// The references must outlive the episode. @throws std::runtime_error for bad input
  /// (unknown policy or ablation, no target, an unwritable directory, a bad params file).
  Episode(const Scene& scene, EpisodeOptions options, const planner::ObjectDatabase& database,
          const Pr2Model& pr2, std::ostream* log = nullptr);
  ~Episode();
  Episode(const Episode&) = delete;
  Episode& operator=(const Episode&) = delete;

  /// Builds and settles the world, sweeps from the start view and hands the scan to the
  /// planner; afterwards either Done() or candidates() lists the views to choose from. Once.
  /// @throws std::runtime_error for a scene that does not settle or a hidden target;
  ///         std::logic_error when called twice.
  void Reset();
  /// One step: the view is the planner policy's choice when `chosen` is empty, else `chosen`
  /// (one of candidates(); `reason` is recorded as the policy's); drives there, sweeps, observes.
  /// Returns false when the robot could not drive to `chosen` (recorded; it leaves the
  /// candidates: choose again). @throws std::logic_error before Reset or once Done;
  /// std::invalid_argument for a view that is not a candidate.
  bool Step(std::optional<planner::ViewPose> chosen = std::nullopt, std::string reason = "");
  /// True once the planner grasped or gave up, or the sim refused a move.
  bool Done() const { return done_; }
  /// Scores the outcome against ground truth and writes episode.json (and, on request, the
  /// clouds and snapshots were written per step); the first call does it, later ones return the
  /// same. @throws std::logic_error unless Done().
  const EpisodeSummary& Result();
  /// The episode.json record, complete once Result() was called.
  const planner::Json& record() const { return record_; }

  /// While not Done: the views to choose from, with cost from the current view and Δ_f when
  /// gains_computed().
  std::vector<planner::ActionGain> candidates() const;
  bool gains_computed() const;
  /// The planner (belief, records, visited views); null before Reset.
  const planner::Recognizer* recognizer() const { return recognizer_.get(); }
  /// The latest scan handed to the planner.
  const planner::Scan& latest_scan() const { return current_.scan; }
  /// The robot's current view.
  planner::ViewPose view() const;

 private:
  struct SweepInfo {
    int points = 0, target_points = 0, self_hits = 0;
    double duration_s = 0.0;
  };
  // The stages.
  void SetUpWorld();
  SweepResult Sweep(int index);
  void StartPlanner();
  void Observe();
  void CompleteStep(const planner::Decision& decision);
  planner::Json StepHead(int k, const planner::ViewPose& view, const planner::StepRecord& record,
                         const planner::Decision& decision) const;
  void WriteStepFiles(int k);
  void LogStep(int k, const planner::ViewPose& view, const planner::StepRecord& record,
               const planner::Decision& decision) const;
  bool Drive(const planner::ViewPose& from, const planner::Decision& decision, planner::Json& head);
  void Score();
  void ScoreGrasp();
  void Recognize();
  void Write();

  using Clock = std::chrono::steady_clock;
  const Clock::time_point t_start_;
  const Scene scene_;
  const EpisodeOptions options_;
  const planner::ObjectDatabase& database_;
  const Pr2Model& pr2_;
  std::ostream* log_;
  planner::PlannerParams loaded_;  // as the file gave them, for the record
  planner::PlannerParams params_;  // with the run's settings applied
  bool oracle_ = false;
  LaserParams laser_;
  std::unique_ptr<planner::Policy> policy_;  // until the recognizer takes it
  std::string policy_name_;
  PreparationCache own_preparations_;
  PreparationCache* preparations_ = nullptr;

  // World set-up.
  std::optional<ObjectCatalog> own_catalog_;
  const ObjectCatalog* catalog_ = nullptr;
  std::optional<World> world_;
  std::vector<ObjectState> objects_;
  ObjectState truth_;
  const planner::ObjectClass* truth_class_ = nullptr;
  // The truth probe (truth_probe.h): the true hypothesis and each step's probe.
  planner::Hypothesis truth_hypothesis_;
  std::vector<TruthProbeStep> probes_;
  double visible_fraction_ = 0.0;
  std::optional<GraspChecker> start_checker_;
  std::vector<std::string> oracle_grasp_;
  planner::SensorRigParams rig_;

  // The sweeps.
  int target_body_ = -1;
  std::vector<int> object_label_of_body_;
  std::vector<int> labels_;  // oracle segmentation: per point of the current scan
  SweepResult current_;
  SweepInfo info_;
  int first_target_points_ = 0;

  // The closed loop.
  std::unique_ptr<planner::Recognizer> recognizer_;
  std::unique_ptr<SnapshotRenderer> renderer_;
  planner::ViewPose view_;  // of the current scan
  planner::Json steps_ = planner::Json::array();
  planner::Json step_timings_ = planner::Json::array();  // kept out of `steps` (determinism)
  planner::Decision decision_;
  bool done_ = false;
  double cost_theta_ = 0.0, cost_h_ = 0.0, cost_0_ = 0.0, motion_s_ = 0.0, sweep_s_ = 0.0;
  double perception_s_ = 0.0, decision_s_ = 0.0, scan_s_ = 0.0, render_s_ = 0.0;
  double settle_s_ = 0.0, scoring_s_ = 0.0;

  // Scoring and writing.
  std::optional<Outcome> outcome_;  // set by a refused move or by scoring
  std::string reason_;
  ReasonKind reason_kind_ = ReasonKind::kNone;  // what campaigns group
  planner::Json score_;                         // null unless the planner grasped
  Recognition recognition_;                     // the recognized metric (Recognize)
  planner::Json record_;
  std::optional<EpisodeSummary> summary_;
};

/// Runs one episode and writes `options.out_dir/episode.json` atomically (plus snapshots and
/// clouds on request). Prints one line per step and a summary to `log` (if not null).
/// @throws std::runtime_error for bad input (unknown policy or ablation, a scene that does not
///         settle, a target hidden from the start view, an unwritable directory); nothing
///         half-written remains.
EpisodeSummary RunEpisode(const Scene& scene, const EpisodeOptions& options,
                          const planner::ObjectDatabase& database, const Pr2Model& pr2,
                          std::ostream* log);

}  // namespace vantage::sim
