#pragma once
/// @file
/// The recognizer: paper Algorithm 1 as a stateful loop around pure functions. Each Step takes
/// one scan and the view it was taken from and returns what to do next, plus a record of why.
/// Step is Observe then Select; a caller that chooses views itself (an external policy) calls
/// the two halves and SelectView in between.
///
///   Step(scan, view):
///     Observe(scan, view):
///       1. Perceive: segment (target = cluster nearest the hint) and, on the first scan only,
///          generate the hypotheses (p = 1/N); later scans refine each living hypothesis by ICP
///          against every scan's target points (track_hypotheses; Algorithm 1 lines 7–8)
///       2. Update: the belief update (UpdateBelief, eq. 13–15) against this observation;
///          f = 1 − M; then, when nothing living explains the view, births from a new
///          registration (births)
///       3. Terminate: empty belief → GiveUp; the rule (default: the belief is certain, pose
///          agreement ≥ Q and the MAP explains the view; or f ≥ Q, with or without agreement, or
///          the grasp-share rule) → Grasp the MAP hypothesis with its first feasible grasp, or
///          GiveUp if it has none; the observation budget → GiveUp
///       4. Candidates: the action grid around the first view minus the views already observed;
///          Δ_f for each (ExpectedUtilityModel) when the policy wants it
///     Select(): the policy picks one → MoveTo, or none → GiveUp(nothing informative); greedy
///       with every Δ_f = 0 first falls back to the view farthest from the observed ones
///       (zero_gain_fallback)
///
/// Never throws for data: failures are GiveUp decisions with a reason. Construction with
/// invalid parameters throws (std::invalid_argument naming the field); so does calling the
/// halves out of order (std::logic_error) or SelectView with a view that is not a candidate.

#include <Eigen/Geometry>
#include <functional>
#include <memory>
#include <optional>
#include <random>
#include <string>
#include <string_view>
#include <vector>

#include "planner/core/hypothesis.h"
#include "planner/core/observation.h"
#include "planner/core/pose.h"
#include "planner/core/scan.h"
#include "planner/decision/belief.h"
#include "planner/decision/grasp.h"
#include "planner/decision/params.h"
#include "planner/decision/policy.h"
#include "planner/decision/utility.h"
#include "planner/objects/object_database.h"
#include "planner/perception/perception.h"
#include "planner/perception/refine.h"
#include "planner/perception/track.h"

namespace vantage::planner {

/// The perception the recognizer calls (injectable so tests can fake it).
struct PerceptionFunctions {
  /// Segments a scan; the target is the cluster nearest `hint_W`.
  std::function<Segmentation(const Scan& scan, const Eigen::Vector3d& hint_W)> segment;
  /// Registers the database to the observation's target and returns the hypotheses.
  std::function<HypothesisSet(const Observation& observation)> hypothesize;
  /// Optional: refines a hypothesis' pose against an observation's target points (ICP); the
  /// recognizer refines the most probable hypothesis once before grasping, against the target
  /// points of every scan so far (DecisionParams::refine_map_pose).
  /// Kept only when it moves at most max_move_m and turns at most max_turn_rad.
  std::function<RefinedHypothesis(const Hypothesis& h, const Observation& observation,
                                  double max_move_m, double max_turn_rad)>
      refine;
  /// Optional: per-step tracking (planner/perception/track.h): refines belief[i] for each i in
  /// `which` against `observation` (target_W: every scan's target points so far), within the
  /// bounds from born_W[i]. One result per entry of `which`.
  std::function<std::vector<TrackedPose>(
      const std::vector<Hypothesis>& belief, const std::vector<int>& which,
      const std::vector<Eigen::Isometry3d>& born_W, const Observation& observation,
      double max_move_m, double max_turn_rad)>
      track;
};

enum class DecisionKind { kMoveTo, kGrasp, kGiveUp };

enum class GiveUpReason {
  kNone,
  kInvalidInput,        ///< a malformed scan, or Step after a final decision
  kPerceptionFailed,    ///< the first scan could not be segmented
  kNoHypotheses,        ///< perception found no candidate class
  kBeliefEmpty,         ///< every hypothesis has p = 0
  kNoFeasibleGrasp,     ///< confident, but the chosen hypothesis has no feasible grasp
  kNoFeasibleAction,    ///< the action grid is empty, or every view was visited or refused
  kNothingInformative,  ///< no action is expected to gain anything (or the policy declined)
  kBudgetExhausted,     ///< max_observations scans taken without reaching the threshold
};

std::string_view ToString(DecisionKind kind);
std::string_view ToString(GiveUpReason reason);

struct Decision {
  DecisionKind kind = DecisionKind::kGiveUp;
  ViewPose view;  ///< kMoveTo: where to go next
  // kGrasp:
  std::string class_name;
  int class_index = -1;
  int hypothesis_index = -1;  ///< into the belief
  Eigen::Isometry3d X_WO = Eigen::Isometry3d::Identity();
  Eigen::Isometry3d X_WG = Eigen::Isometry3d::Identity();
  std::string grasp_name;
  // kGiveUp:
  GiveUpReason reason = GiveUpReason::kNone;
  std::string message;
};

/// One hypothesis as the step left it.
struct HypothesisRecord {
  std::string class_name;
  int class_index = -1;
  int stable_pose_index = -1;
  int symmetric_pose_index = 0;
  PlanarPose pose;  ///< x, y, yaw of X_WO
  double z_m = 0.0;
  double p = 0.0;             ///< after this step's update
  double p_normalised = 0.0;  ///< p / M (0 when M = 0)
  WeightRecord weight;        ///< this step's weight (weight = 1 when there was no update)
};

/// Wall times of the step's parts, s. Not deterministic: keep them apart when comparing records.
struct StepTimings {
  double perception_s = 0.0;
  double update_s = 0.0;
  double selection_s = 0.0;
  double total_s = 0.0;
};

/// Everything one Step saw and decided. Every number is finite.
struct StepRecord {
  int step = 0;  ///< 0-based
  ViewPose view;
  Eigen::Vector3d sensor_origin_W = Eigen::Vector3d::Zero();  ///< from the observation
  PerceptionStatus perception_status = PerceptionStatus::kOk;
  std::string perception_message;
  int target_points = 0;
  int obstacle_points = 0;
  int primitives = 0;
  /// Later steps: obstacle clusters (and their points) moved into the target because they lie
  /// inside the belief's footprint of it (target_tracking.h). Counted in target_points.
  int absorbed_clusters = 0;
  int absorbed_points = 0;
  /// First step only (hypotheses are generated once): every database class's best
  /// registration fitness (m, by class name) and the candidates (fitness < e_T).
  std::vector<std::pair<std::string, double>> class_fitness_m;
  std::vector<std::string> candidate_classes;
  /// Later steps with DecisionParams::track_hypotheses: hypotheses refined against the
  /// accumulated target points before the update, and those that moved (belief index, how far).
  int tracked = 0;
  struct Move {
    int index = -1;
    double moved_m = 0.0;
    double turned_rad = 0.0;
  };
  std::vector<Move> moves;
  /// Hypotheses born at this step from a new registration (DecisionParams::births), appended
  /// to the belief; 0 when none (the rule did not fire, or nothing new registered).
  int births = 0;
  bool belief_updated = false;
  std::vector<HypothesisRecord> hypotheses;
  double mass = 0.0;
  double utility = 0.0;          ///< f after this step
  int map_index = -1;            ///< most probable hypothesis (lowest index on ties), −1 if none
  double map_probability = 0.0;  ///< its normalised probability
  std::vector<ActionGain> actions;  ///< the candidates with Δ_f, cost and Δ_f / cost
  int chosen_action = -1;           ///< index into actions for kMoveTo, else −1
  std::string policy_reason;
  /// Views the policy chose first that the move check refused, in order, with the reason; the
  /// policy then chose again among the rest (chosen_action is the one it settled on).
  std::vector<std::pair<ViewPose, std::string>> refused_moves;
  std::vector<GraspCandidate> grasps;  ///< the MAP hypothesis' grasps, when checked
  double grasp_share = 0.0;  ///< grasp-share rule: normalised mass served by the chosen grasp
  /// utility+agreement rule, once f ≥ Q: normalised mass of the hypotheses agreeing with the MAP
  double pose_agreement = 0.0;
  /// Grasp steps with refine_map_pose: what refining the most probable hypothesis did
  /// (attempted false when it was not tried). decision.X_WO is the refined pose when refined.
  bool refinement_attempted = false;
  RefinedHypothesis refinement;
  Decision decision;
  StepTimings timings;
};

class Recognizer {
 public:
  /// `classes` (the object database's classes, for grasps and names) must outlive the
  /// recognizer. `policy` must not be null; `perception` must have both functions.
  /// @throws std::invalid_argument for invalid params (the message names the field), a null
  ///         policy or missing perception functions.
  Recognizer(const std::vector<ObjectClass>& classes, const Eigen::Vector3d& hint_W,
             DecisionParams params, std::unique_ptr<Policy> policy, PerceptionFunctions perception);

  /// One iteration of Algorithm 1 for the scan taken from `view`: Observe, then (unless that
  /// decided) Select.
  Decision Step(const Scan& scan, const ViewPose& view);

  /// Perceive, update and terminate on the scan taken from `view`, then list the candidate
  /// views (with Δ_f when the policy needs it). Returns the final decision (Grasp or GiveUp,
  /// recorded) or nullopt when a view is to be chosen (awaiting_choice(); call Select or
  /// SelectView). @throws std::logic_error when the previous step still awaits its choice.
  std::optional<Decision> Observe(const Scan& scan, const ViewPose& view);
  /// The policy chooses among the candidates (asking again while the move check refuses).
  /// @throws std::logic_error unless awaiting_choice().
  Decision Select();
  /// The caller chooses `view` (an external policy); `reason` goes into the record. Returns the
  /// decision, or nullopt when the move check refused the view (recorded in the step's
  /// refused_moves; it leaves the candidates: choose again). @throws std::logic_error unless
  /// awaiting_choice(), std::invalid_argument for a view that is not a candidate.
  std::optional<Decision> SelectView(const ViewPose& view, std::string reason = "");

  /// True between an Observe that returned nullopt and the Select that decides.
  bool awaiting_choice() const { return pending_.has_value(); }
  /// While awaiting_choice(): the candidates in order, each with its view, cost c(a) from the
  /// current view and Δ_f (0 when gains were not computed: see gains_computed()).
  std::vector<ActionGain> candidate_actions() const;
  /// While awaiting_choice(): whether the candidates carry Δ_f (the policy needs gains, or
  /// params.record_gains_for_all_policies).
  bool gains_computed() const;
  /// While awaiting_choice(): the record of the step so far (no decision yet); else null.
  const StepRecord* pending_record() const { return pending_ ? &pending_->record : nullptr; }

  /// Why the robot cannot move from where it is to a view (empty: it can). Set by whoever
  /// drives the robot (the sim: World::CheckMove); without one every view is reachable.
  using MoveCheck = std::function<std::string(const ViewPose& to)>;
  /// A view the policy picks that the check refuses is left out and the policy asks again
  /// (recorded in StepRecord::refused_moves); when every remaining view is refused, Step gives up
  /// with kNoFeasibleAction.
  void SetMoveCheck(MoveCheck check) { move_check_ = std::move(check); }

  const std::vector<StepRecord>& records() const { return records_; }
  const std::vector<Hypothesis>& belief() const { return belief_; }
  /// The latest successfully segmented observation (primitives, target and obstacle points), or
  /// null before the first one. For display and records; the belief already accounts for it.
  const Observation* last_observation() const {
    return have_observation_ ? &last_observation_ : nullptr;
  }
  const std::vector<ViewPose>& visited() const { return visited_; }
  const std::vector<ViewPose>& action_grid() const { return grid_; }
  const DecisionParams& params() const { return params_; }
  const Policy& policy() const { return *policy_; }
  /// True once a Grasp or GiveUp was returned.
  bool finished() const { return finished_; }

 private:
  // A step between Observe and its choice.
  struct PendingStep {
    StepRecord record;
    ViewPose view;
    std::vector<int> candidates;    // indices into grid_, not yet visited nor refused
    std::vector<int> action_of;     // per candidate its index into record.actions
    std::vector<ActionGain> gains;  // per candidate (same order), or empty
  };

  Decision Finish(StepRecord& record, Decision decision);
  /// Per-step tracking of the living hypotheses against every scan's target points and this
  /// one's (`observation`); moved hypotheses get fresh cached geometry, and the expected-utility
  /// model is rebuilt when one of its members moved.
  void TrackBelief(const Observation& observation, StepRecord& record);
  /// Births (DecisionParams::births) after this step's update: new hypotheses from registering
  /// every scan's target points, weighed against `observation` and appended to the belief.
  void GiveBirth(const Observation& observation, std::vector<WeightRecord>& weights,
                 StepRecord& record);
  // The stages of Observe (Algorithm 1); each fills its part of `record`.
  std::optional<Decision> Perceive(const Scan& scan, const ViewPose& view, StepRecord& record,
                                   Segmentation& segmentation);
  std::vector<double> Update(const Segmentation& segmentation, StepRecord& record);
  std::optional<Decision> Terminate(StepRecord& record, const std::vector<double>& normalised);
  std::optional<Decision> ListCandidates(PendingStep& step);
  std::vector<ActionGain> ExpectedGains(const ViewPose& view,
                                        const std::vector<ViewPose>& candidate_views);
  // Terminate's parts.
  Hypothesis RefinedMap(const Hypothesis& map, StepRecord& record) const;
  double PoseAgreement(const Hypothesis& map, const ObjectClass* map_class,
                       const std::vector<double>& normalised) const;
  int MostSharedGrasp(const std::vector<GraspCandidate>& grasps,
                      const std::vector<double>& normalised, double& share) const;
  // Select's part: the move to candidate `c` of the pending step, or nullopt when refused.
  std::optional<Decision> TryCandidate(int c);
  Decision FinishPending(Decision decision);

  const std::vector<ObjectClass>* classes_;
  Eigen::Vector3d hint_W_;
  DecisionParams params_;
  std::unique_ptr<Policy> policy_;
  PerceptionFunctions perception_;
  MoveCheck move_check_;
  std::mt19937_64 rng_;

  bool started_ = false;
  bool finished_ = false;
  ViewPose start_;
  std::vector<ViewPose> grid_;
  std::vector<ViewPose> visited_;
  std::vector<Hypothesis> belief_;
  std::vector<Eigen::Isometry3d> born_W_;  ///< each hypothesis' pose when it was generated
  Observation last_observation_;
  bool have_observation_ = false;
  std::vector<Eigen::Vector3d> all_target_W_;    ///< every segmented scan's target points
  BeliefCache belief_cache_;                     ///< the hypotheses' geometry, kept across updates
  std::unique_ptr<ExpectedUtilityModel> model_;  ///< built once: the hypotheses do not move
  std::vector<int> model_members_;               ///< belief index of each of the model's hypotheses
  std::vector<StepRecord> records_;
  std::optional<PendingStep> pending_;
};

/// The normalised probability of each hypothesis (p / M; all 0 when M = 0).
std::vector<double> NormalisedBelief(const std::vector<Hypothesis>& belief);

/// Index of the most probable hypothesis (lowest index on ties), −1 when none has p > 0.
int MostProbable(const std::vector<Hypothesis>& belief);

}  // namespace vantage::planner
