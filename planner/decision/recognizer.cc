#include "planner/decision/recognizer.h"

#include <Eigen/Geometry>
#include <algorithm>
#include <chrono>
#include <cmath>
#include <stdexcept>

#include "common/check.h"
#include "planner/decision/actions.h"
#include "planner/decision/target_tracking.h"
#include "planner/objects/pose_distance.h"

namespace vantage::planner {
namespace {

using Clock = std::chrono::steady_clock;

double Seconds(Clock::time_point from, Clock::time_point to) {
  return std::chrono::duration<double>(to - from).count();
}

Decision GiveUp(GiveUpReason reason, std::string message) {
  Decision d;
  d.kind = DecisionKind::kGiveUp;
  d.reason = reason;
  d.message = std::move(message);
  return d;
}

// The hypothesis with every k-th template point (and normal), at most `max_points` of them:
// the expected-utility model compares every pair of hypotheses point by point.
Hypothesis Thinned(const Hypothesis& h, int max_points) {
  const size_t n = h.cloud_W.size();
  if (max_points <= 0 || n <= static_cast<size_t>(max_points)) return h;
  const size_t stride = (n + static_cast<size_t>(max_points) - 1) / static_cast<size_t>(max_points);
  Hypothesis out = h;
  out.cloud_W.clear();
  out.normals_W.clear();
  for (size_t i = 0; i < n; i += stride) {
    out.cloud_W.push_back(h.cloud_W[i]);
    if (i < h.normals_W.size()) out.normals_W.push_back(h.normals_W[i]);
  }
  return out;
}

}  // namespace

std::string_view ToString(DecisionKind kind) {
  switch (kind) {
    case DecisionKind::kMoveTo:
      return "move_to";
    case DecisionKind::kGrasp:
      return "grasp";
    case DecisionKind::kGiveUp:
      return "give_up";
  }
  return "unknown";
}

std::string_view ToString(GiveUpReason reason) {
  switch (reason) {
    case GiveUpReason::kNone:
      return "none";
    case GiveUpReason::kInvalidInput:
      return "invalid_input";
    case GiveUpReason::kPerceptionFailed:
      return "perception_failed";
    case GiveUpReason::kNoHypotheses:
      return "no_hypotheses";
    case GiveUpReason::kBeliefEmpty:
      return "belief_empty";
    case GiveUpReason::kNoFeasibleGrasp:
      return "no_feasible_grasp";
    case GiveUpReason::kNoFeasibleAction:
      return "no_feasible_action";
    case GiveUpReason::kNothingInformative:
      return "nothing_informative";
    case GiveUpReason::kBudgetExhausted:
      return "budget_exhausted";
  }
  return "unknown";
}

std::vector<double> NormalisedBelief(const std::vector<Hypothesis>& belief) {
  const double m = Mass(belief);
  std::vector<double> out(belief.size(), 0.0);
  if (!(m > 0.0)) return out;
  for (size_t i = 0; i < belief.size(); ++i) {
    const double p = belief[i].p;
    out[i] = std::isfinite(p) && p > 0.0 ? p / m : 0.0;
  }
  return out;
}

int MostProbable(const std::vector<Hypothesis>& belief) {
  int best = -1;
  for (size_t i = 0; i < belief.size(); ++i) {
    const double p = belief[i].p;
    if (!(std::isfinite(p) && p > 0.0)) continue;
    if (best < 0 || p > belief[best].p) best = static_cast<int>(i);
  }
  return best;
}

Recognizer::Recognizer(const std::vector<ObjectClass>& classes, const Eigen::Vector3d& hint_W,
                       DecisionParams params, std::unique_ptr<Policy> policy,
                       PerceptionFunctions perception)
    : classes_(&classes),
      hint_W_(hint_W),
      params_(std::move(params)),
      policy_(std::move(policy)),
      perception_(std::move(perception)),
      rng_(params_.seed) {
  if (const auto error = Validate(params_)) {
    throw std::invalid_argument("decision parameters: " + *error);
  }
  if (!hint_W_.allFinite()) throw std::invalid_argument("recognizer: the hint point is not finite");
  if (policy_ == nullptr) throw std::invalid_argument("recognizer: policy is null");
  if (!perception_.segment || !perception_.hypothesize) {
    throw std::invalid_argument("recognizer: perception.segment and .hypothesize are required");
  }
}

Decision Recognizer::Finish(StepRecord& record, Decision decision) {
  if (decision.kind != DecisionKind::kMoveTo) finished_ = true;
  record.decision = decision;
  records_.push_back(record);
  return decision;
}

void Recognizer::TrackBelief(const Observation& observation, StepRecord& record) {
  double p_max = 0.0;
  for (const Hypothesis& h : belief_) {
    if (std::isfinite(h.p)) p_max = std::max(p_max, h.p);
  }
  const double cut = params_.gain_min_relative_p * p_max;
  std::vector<int> which;
  for (size_t i = 0; i < belief_.size(); ++i) {
    if (std::isfinite(belief_[i].p) && belief_[i].p > 0.0 && belief_[i].p >= cut) {
      which.push_back(static_cast<int>(i));
    }
  }
  if (which.empty()) return;
  Observation combined = observation;
  combined.target_W = all_target_W_;
  combined.target_W.insert(combined.target_W.end(), observation.target_W.begin(),
                           observation.target_W.end());
  const std::vector<TrackedPose> tracked = perception_.track(
      belief_, which, born_W_, combined, params_.track_max_move_m, params_.track_max_turn_rad);
  record.tracked = static_cast<int>(which.size());
  const bool cached = belief_cache_.geometries.size() == belief_.size();
  bool model_member_moved = false;
  for (size_t k = 0; k < which.size() && k < tracked.size(); ++k) {
    if (!tracked[k].moved) continue;
    const int i = which[k];
    MoveHypothesis(belief_[i], tracked[k].X_WO);
    record.moves.push_back({i, tracked[k].moved_m, tracked[k].turned_rad});
    if (cached) {
      const double spacing = belief_cache_.geometries[i].spacing_m;
      belief_cache_.geometries[i] = MakeHypothesisGeometry(belief_[i], params_.belief, spacing);
      belief_cache_.turned[i].clear();
    }
    // The expected-utility model is an approximation already (thinned query points, an 8 mm
    // dead band in every distance): a member that moved by less than 4 mm and 0.05 rad keeps
    // its place in it, which spares a rebuild of the model at nearly every step (ICP settles
    // most hypotheses by about a millimetre). The belief update always uses the new pose.
    const bool far = tracked[k].moved_m > 0.004 || tracked[k].turned_rad > 0.05;
    model_member_moved =
        model_member_moved ||
        (far && std::find(model_members_.begin(), model_members_.end(), i) != model_members_.end());
  }
  if (model_member_moved) model_.reset();
}

void Recognizer::GiveBirth(const Observation& observation, std::vector<WeightRecord>& weights,
                           StepRecord& record) {
  double best_weight = 0.0, living_p = 0.0;
  int living = 0;
  for (size_t i = 0; i < belief_.size(); ++i) {
    if (!(std::isfinite(belief_[i].p) && belief_[i].p > 0.0)) continue;
    ++living;
    living_p += belief_[i].p;
    if (weights[i].weighed) best_weight = std::max(best_weight, weights[i].weight);
  }
  if (living > 0 && best_weight >= params_.birth_fitness_weight) return;
  Observation combined = observation;
  combined.target_W = all_target_W_;
  HypothesisSet set = perception_.hypothesize(combined);
  if (set.status != PerceptionStatus::kOk) return;
  std::vector<Hypothesis> newborns;
  for (Hypothesis& h : set.hypotheses) {
    const ObjectClass* c = h.class_index >= 0 && h.class_index < static_cast<int>(classes_->size())
                               ? &(*classes_)[h.class_index]
                               : nullptr;
    bool known = false;
    for (const Hypothesis& o : belief_) {
      if (!(std::isfinite(o.p) && o.p > 0.0) || o.class_index != h.class_index) continue;
      const double d = (o.X_WO.translation() - h.X_WO.translation()).norm();
      const double a =
          c != nullptr ? RotationModuloSymmetry(*c, o.X_WO.linear(), h.X_WO.linear())
                       : Eigen::AngleAxisd(o.X_WO.linear().transpose() * h.X_WO.linear()).angle();
      if (d <= params_.agreement_position_m && a <= params_.agreement_angle_rad) {
        known = true;
        break;
      }
    }
    if (!known) newborns.push_back(std::move(h));
  }
  if (newborns.empty()) return;
  const double p = living > 0 ? living_p / living : 1.0 / static_cast<double>(newborns.size());
  for (Hypothesis& h : newborns) h.p = p;
  BeliefUpdate update =
      UpdateBelief(std::move(newborns), observation, params_.belief, nullptr, params_.num_threads);
  record.births = static_cast<int>(update.belief.size());
  for (size_t k = 0; k < update.belief.size(); ++k) {
    born_W_.push_back(update.belief[k].X_WO);
    belief_.push_back(std::move(update.belief[k]));
    weights.push_back(update.weights[k]);
  }
  model_.reset();
}

Decision Recognizer::Step(const Scan& scan, const ViewPose& view) {
  if (std::optional<Decision> final_decision = Observe(scan, view)) return *final_decision;
  return Select();
}

std::optional<Decision> Recognizer::Observe(const Scan& scan, const ViewPose& view) {
  if (pending_) throw std::logic_error("Recognizer::Observe: the previous step awaits its choice");
  const Clock::time_point t0 = Clock::now();
  StepRecord record;
  record.step = static_cast<int>(records_.size());
  record.view = view;
  if (finished_) {
    // Not recorded: the episode is over.
    return GiveUp(GiveUpReason::kInvalidInput, "Step called after a final decision");
  }
  if (scan.p_W.size() != scan.origin_W.size() || !std::isfinite(view.base_angle_rad) ||
      !std::isfinite(view.torso_m)) {
    return Finish(record, GiveUp(GiveUpReason::kInvalidInput,
                                 "scan.p_W and scan.origin_W differ in size, or the view is "
                                 "not finite"));
  }

  // 1. Perception.
  Segmentation segmentation;
  if (std::optional<Decision> failed = Perceive(scan, view, record, segmentation)) {
    record.timings.total_s = record.timings.perception_s = Seconds(t0, Clock::now());
    return Finish(record, std::move(*failed));
  }
  visited_.push_back(view);
  const Clock::time_point t1 = Clock::now();
  record.timings.perception_s = Seconds(t0, t1);

  // 2. Belief update.
  const std::vector<double> normalised = Update(segmentation, record);
  const Clock::time_point t2 = Clock::now();
  record.timings.update_s = Seconds(t1, t2);
  auto finish = [&](Decision d) {
    const Clock::time_point t3 = Clock::now();
    record.timings.selection_s = Seconds(t2, t3);
    record.timings.total_s = Seconds(t0, t3);
    return Finish(record, std::move(d));
  };

  // 3. Termination.
  if (std::optional<Decision> final_decision = Terminate(record, normalised)) {
    return finish(std::move(*final_decision));
  }

  // 4. The candidates of action selection (Select chooses among them).
  PendingStep step;
  step.view = view;
  step.record = std::move(record);
  if (std::optional<Decision> none = ListCandidates(step)) {
    record = std::move(step.record);
    return finish(std::move(*none));
  }
  const Clock::time_point t3 = Clock::now();
  step.record.timings.selection_s = Seconds(t2, t3);
  step.record.timings.total_s = Seconds(t0, t3);
  pending_ = std::move(step);
  return std::nullopt;
}

std::optional<Decision> Recognizer::Perceive(const Scan& scan, const ViewPose& view,
                                             StepRecord& record, Segmentation& segmentation) {
  segmentation = perception_.segment(scan, hint_W_);
  record.perception_status = segmentation.status;
  record.perception_message = segmentation.message;
  const bool segmented = segmentation.status == PerceptionStatus::kOk;
  if (segmented && started_) {
    // Later scans: obstacle clusters inside the belief's footprint of the target are the
    // target's own pieces (target_tracking.h).
    const TrackingRecord tracked = AbsorbTargetFragments(
        segmentation.observation, belief_, NormalisedBelief(belief_), params_.tracking);
    record.absorbed_clusters = tracked.absorbed_clusters;
    record.absorbed_points = tracked.absorbed_points;
  }
  const auto record_observation = [&] {
    const Observation& o = segmentation.observation;
    record.sensor_origin_W =
        o.sensor_origin_W.allFinite() ? o.sensor_origin_W : Eigen::Vector3d::Zero();
    record.target_points = static_cast<int>(o.target_W.size());
    record.obstacle_points = static_cast<int>(o.obstacle_W.size());
    record.primitives = static_cast<int>(o.primitives.size());
  };
  if (segmented) record_observation();
  if (started_) {
    // Later scans: the living hypotheses follow the evidence (Algorithm 1 lines 7–8).
    if (segmented && params_.track_hypotheses && perception_.track) {
      TrackBelief(segmentation.observation, record);
    }
    return std::nullopt;
  }
  if (!segmented) {
    return GiveUp(GiveUpReason::kPerceptionFailed, "first scan: " + segmentation.message);
  }
  // The first scan: registration generates the hypotheses.
  HypothesisSet set = perception_.hypothesize(segmentation.observation);
  for (size_t c = 0; c < set.class_fitness_m.size() && c < classes_->size(); ++c) {
    const double e = set.class_fitness_m[c];
    record.class_fitness_m.emplace_back((*classes_)[c].name, std::isfinite(e) ? e : -1.0);
  }
  for (const int c : set.candidate_classes) {
    if (c >= 0 && c < static_cast<int>(classes_->size())) {
      record.candidate_classes.push_back((*classes_)[c].name);
    }
  }
  if (set.status != PerceptionStatus::kOk || set.hypotheses.empty()) {
    const std::string why = set.status != PerceptionStatus::kOk
                                ? set.message
                                : std::string("no class registered below the fitness threshold");
    return GiveUp(GiveUpReason::kNoHypotheses, "first scan: " + why);
  }
  belief_ = std::move(set.hypotheses);
  born_W_.clear();
  for (const Hypothesis& h : belief_) born_W_.push_back(h.X_WO);
  // The first scan too: the hint's cluster may be only part of the target (a bowl's near wall
  // and its far inside can part), and the rest, filed as obstacles, would veto every
  // hypothesis through the priors. The new hypotheses say where the target is.
  const TrackingRecord tracked = AbsorbTargetFragments(segmentation.observation, belief_,
                                                       NormalisedBelief(belief_), params_.tracking);
  record.absorbed_clusters = tracked.absorbed_clusters;
  record.absorbed_points = tracked.absorbed_points;
  record_observation();
  started_ = true;
  start_ = view;
  grid_ = MakeActionGrid(params_.grid, start_);
  return std::nullopt;
}

std::vector<double> Recognizer::Update(const Segmentation& segmentation, StepRecord& record) {
  std::vector<WeightRecord> weights(belief_.size());
  if (segmentation.status == PerceptionStatus::kOk) {
    BeliefUpdate update = UpdateBelief(std::move(belief_), segmentation.observation, params_.belief,
                                       &belief_cache_, params_.num_threads);
    belief_ = std::move(update.belief);
    weights = std::move(update.weights);
    last_observation_ = segmentation.observation;
    have_observation_ = true;
    all_target_W_.insert(all_target_W_.end(), segmentation.observation.target_W.begin(),
                         segmentation.observation.target_W.end());
    record.belief_updated = true;
    if (params_.births && record.step > 0) {
      GiveBirth(segmentation.observation, weights, record);
    }
  } else {
    for (size_t i = 0; i < belief_.size(); ++i) {
      weights[i].p_before = weights[i].p_after = std::max(belief_[i].p, 0.0);
    }
  }
  record.mass = Mass(belief_);
  record.utility = Utility(belief_);
  std::vector<double> normalised = NormalisedBelief(belief_);
  for (size_t i = 0; i < belief_.size(); ++i) {
    const Hypothesis& h = belief_[i];
    HypothesisRecord hr;
    hr.class_name = h.class_name;
    hr.class_index = h.class_index;
    hr.stable_pose_index = h.stable_pose_index;
    hr.symmetric_pose_index = h.symmetric_pose_index;
    hr.pose = ToPlanarPose(h.X_WO);
    hr.z_m = h.X_WO.translation().z();
    hr.p = std::isfinite(h.p) ? std::max(h.p, 0.0) : 0.0;
    hr.p_normalised = normalised[i];
    hr.weight = weights[i];
    record.hypotheses.push_back(std::move(hr));
  }
  record.map_index = MostProbable(belief_);
  record.map_probability = record.map_index >= 0 ? normalised[record.map_index] : 0.0;
  return normalised;
}

// The pose grasped: the MAP hypothesis, refined once against every scan's target points.
Hypothesis Recognizer::RefinedMap(const Hypothesis& map, StepRecord& record) const {
  if (!params_.refine_map_pose || !perception_.refine || !have_observation_) return map;
  Observation combined = last_observation_;
  combined.target_W = all_target_W_;
  RefinedHypothesis r =
      perception_.refine(map, combined, params_.refine_max_move_m, params_.refine_max_turn_rad);
  record.refinement_attempted = true;
  Hypothesis chosen = r.refined ? r.hypothesis : map;
  r.hypothesis = Hypothesis();  // the record keeps the figures, not the clouds
  record.refinement = std::move(r);
  return chosen;
}

// The normalised mass of the hypotheses of the MAP's class within the agreement tolerances of
// its pose (rotation modulo the class's symmetry).
double Recognizer::PoseAgreement(const Hypothesis& map, const ObjectClass* map_class,
                                 const std::vector<double>& normalised) const {
  double share = 0.0;
  for (size_t i = 0; i < belief_.size(); ++i) {
    if (normalised[i] <= 0.0) continue;
    const Hypothesis& h = belief_[i];
    if (h.class_index != map.class_index) continue;
    const double d = (h.X_WO.translation() - map.X_WO.translation()).norm();
    const double angle =
        map_class != nullptr
            ? RotationModuloSymmetry(*map_class, map.X_WO.linear(), h.X_WO.linear())
            : Eigen::AngleAxisd(map.X_WO.linear().transpose() * h.X_WO.linear()).angle();
    if (d <= params_.agreement_position_m && angle <= params_.agreement_angle_rad) {
      share += normalised[i];
    }
  }
  return share;
}

// The feasible grasp whose pose the most normalised mass shares (first on ties), −1 if none.
int Recognizer::MostSharedGrasp(const std::vector<GraspCandidate>& grasps,
                                const std::vector<double>& normalised, double& best_share) const {
  int best = -1;
  best_share = 0.0;
  for (size_t g = 0; g < grasps.size(); ++g) {
    if (!grasps[g].feasible) continue;
    double share = 0.0;
    for (size_t i = 0; i < belief_.size(); ++i) {
      if (normalised[i] <= 0.0) continue;
      const Hypothesis& h = belief_[i];
      if (h.class_index < 0 || h.class_index >= static_cast<int>(classes_->size())) continue;
      for (const Grasp& other : (*classes_)[h.class_index].grasps) {
        if (SameGrasp(grasps[g].X_WG, h.X_WO * other.X_OG, params_.grasp)) {
          share += normalised[i];
          break;
        }
      }
    }
    if (best < 0 || share > best_share) {
      best = static_cast<int>(g);
      best_share = share;
    }
  }
  return best;
}

std::optional<Decision> Recognizer::Terminate(StepRecord& record,
                                              const std::vector<double>& normalised) {
  if (record.map_index < 0) {
    return GiveUp(GiveUpReason::kBeliefEmpty, "every hypothesis has probability 0");
  }
  const Hypothesis& map = belief_[record.map_index];
  auto grasp_decision = [&](const Hypothesis& chosen, const GraspCandidate& g) {
    Decision d;
    d.kind = DecisionKind::kGrasp;
    d.class_name = chosen.class_name;
    d.class_index = chosen.class_index;
    d.hypothesis_index = record.map_index;
    d.X_WO = chosen.X_WO;
    d.X_WG = g.X_WG;
    d.grasp_name = g.name;
    return d;
  };
  const ObjectClass* map_class =
      map.class_index >= 0 && map.class_index < static_cast<int>(classes_->size())
          ? &(*classes_)[map.class_index]
          : nullptr;
  const double q = params_.utility_threshold;
  bool agreed = true;
  const bool certain_rule = params_.termination == TerminationRule::kAgreement;
  if ((params_.termination == TerminationRule::kUtilityAndAgreement && record.utility >= q) ||
      certain_rule) {
    record.pose_agreement = PoseAgreement(map, map_class, normalised);
    agreed = record.pose_agreement >= q;
  }
  // kAgreement: the MAP must also have explained this step's observation.
  const WeightRecord& map_weight = record.hypotheses[record.map_index].weight;
  const bool map_explains = record.belief_updated && map_weight.weighed &&
                            map_weight.PenaltyReasons().empty() &&
                            map_weight.fitness_weight >= params_.certain_min_fitness_weight;
  const bool fire = certain_rule ? agreed && map_explains
                                 : (params_.termination == TerminationRule::kUtility ||
                                    params_.termination == TerminationRule::kUtilityAndAgreement) &&
                                       record.utility >= q && agreed;
  if (fire) {
    if (map_class == nullptr) {
      return GiveUp(GiveUpReason::kNoFeasibleGrasp,
                    "the most probable hypothesis names no class of the database");
    }
    const Hypothesis chosen = RefinedMap(map, record);
    record.grasps = EvaluateGrasps(chosen, *map_class, last_observation_, params_.grasp);
    for (const auto& g : record.grasps) {
      if (g.feasible) return grasp_decision(chosen, g);
    }
    return GiveUp(GiveUpReason::kNoFeasibleGrasp,
                  (certain_rule ? "the belief is certain" : "f >= Q") +
                      std::string(" but no grasp of ") + map.class_name + " is feasible");
  }
  if (params_.termination == TerminationRule::kGraspShare && map_class != nullptr) {
    const Hypothesis chosen = RefinedMap(map, record);
    record.grasps = EvaluateGrasps(chosen, *map_class, last_observation_, params_.grasp);
    const int best = MostSharedGrasp(record.grasps, normalised, record.grasp_share);
    if (best >= 0 && record.grasp_share >= q) return grasp_decision(chosen, record.grasps[best]);
  }
  if (static_cast<int>(visited_.size()) >= params_.max_observations) {
    // Why the termination rule did not fire: f below Q, or (f reached Q) the hypotheses
    // holding the mass did not agree on one pose, or no grasp was shared enough.
    std::string why = "f = " + std::to_string(record.utility) + " < Q";
    if (certain_rule) {
      why = "the pose agreement = " + std::to_string(record.pose_agreement) +
            (agreed ? " >= Q but the most probable hypothesis did not explain the last view"
                    : " < Q");
    } else if (record.utility >= q) {
      why = params_.termination == TerminationRule::kGraspShare
                ? "f = " + std::to_string(record.utility) +
                      " but the best grasp's share = " + std::to_string(record.grasp_share) + " < Q"
                : "f = " + std::to_string(record.utility) +
                      " >= Q but the pose agreement = " + std::to_string(record.pose_agreement) +
                      " < Q";
    }
    return GiveUp(GiveUpReason::kBudgetExhausted,
                  std::to_string(visited_.size()) + " observations taken, " + why);
  }
  return std::nullopt;
}

std::optional<Decision> Recognizer::ListCandidates(PendingStep& step) {
  std::vector<ViewPose> candidate_views;
  for (size_t i = 0; i < grid_.size(); ++i) {
    const bool seen = std::any_of(visited_.begin(), visited_.end(),
                                  [&](const ViewPose& v) { return SameView(v, grid_[i]); });
    if (seen) continue;
    step.candidates.push_back(static_cast<int>(i));
    candidate_views.push_back(grid_[i]);
  }
  if (step.candidates.empty()) {
    return GiveUp(GiveUpReason::kNoFeasibleAction,
                  grid_.empty() ? "the action grid has no feasible view"
                                : "every view of the action grid was observed");
  }
  if (policy_->NeedsGains() || params_.record_gains_for_all_policies) {
    step.gains = ExpectedGains(step.view, candidate_views);
  }
  step.record.actions = step.gains;
  if (step.record.actions.empty()) {
    for (const ViewPose& v : candidate_views) {
      ActionGain g;
      g.view = v;
      g.cost = ActionCost(step.view, v, params_.cost);
      step.record.actions.push_back(g);
    }
  }
  step.action_of.resize(step.candidates.size());
  for (size_t i = 0; i < step.action_of.size(); ++i) step.action_of[i] = static_cast<int>(i);
  return std::nullopt;
}

// Δ_f of every candidate view from `view`, with cost and Δ_f / cost (eq. 19–23, 10).
std::vector<ActionGain> Recognizer::ExpectedGains(const ViewPose& view,
                                                  const std::vector<ViewPose>& candidate_views) {
  // Hypotheses far below the most probable one add at most their tiny mass to Δ_f; p never
  // grows, so the model is built once over those that count at its first use and stays
  // valid: later steps pass p = 0 for members that have dropped below the cut since.
  double p_max = 0.0;
  for (const Hypothesis& h : belief_) {
    if (std::isfinite(h.p)) p_max = std::max(p_max, h.p);
  }
  const double cut = params_.gain_min_relative_p * p_max;
  if (model_ == nullptr) {
    std::vector<Hypothesis> members;
    std::vector<const HypothesisGeometry*> geometries;  // the belief update's, when unthinned
    const bool thinned = params_.utility_max_points > 0;
    const bool cached = belief_cache_.geometries.size() == belief_.size();
    model_members_.clear();
    for (size_t i = 0; i < belief_.size(); ++i) {
      if (std::isfinite(belief_[i].p) && belief_[i].p > 0.0 && belief_[i].p >= cut) {
        members.push_back(Thinned(belief_[i], params_.utility_max_points));
        geometries.push_back(!thinned && cached ? &belief_cache_.geometries[i] : nullptr);
        model_members_.push_back(static_cast<int>(i));
      }
    }
    model_ = std::make_unique<ExpectedUtilityModel>(members, params_.belief, params_.num_threads,
                                                    params_.utility_query_points, geometries);
  }
  std::vector<double> p_members(model_members_.size(), 0.0);
  for (size_t m = 0; m < model_members_.size(); ++m) {
    const double p = belief_[model_members_[m]].p;
    p_members[m] = std::isfinite(p) && p >= cut ? p : 0.0;
  }
  std::vector<ActionGain> gains = model_->EvaluateAll(
      p_members, candidate_views,
      have_observation_ ? last_observation_.primitives : std::vector<ObstaclePrimitive>{},
      params_.rig, params_.num_threads);
  for (auto& g : gains) {
    g.cost = ActionCost(view, g.view, params_.cost);
    g.gain_per_cost = g.cost > 0.0 ? g.gain / g.cost : 0.0;
  }
  return gains;
}

std::vector<ActionGain> Recognizer::candidate_actions() const {
  std::vector<ActionGain> out;
  if (!pending_) return out;
  for (const int a : pending_->action_of) out.push_back(pending_->record.actions[a]);
  return out;
}

bool Recognizer::gains_computed() const { return pending_ && !pending_->gains.empty(); }

Decision Recognizer::FinishPending(Decision decision) {
  VANTAGE_CHECK(pending_);
  StepRecord record = std::move(pending_->record);
  pending_.reset();
  return Finish(record, std::move(decision));
}

std::optional<Decision> Recognizer::TryCandidate(int c) {
  VANTAGE_CHECK(pending_ && c >= 0 && c < static_cast<int>(pending_->candidates.size()));
  PendingStep& step = *pending_;
  const ViewPose target = grid_[step.candidates[c]];
  std::string refused = move_check_ ? move_check_(target) : std::string();
  if (refused.empty()) {
    step.record.chosen_action = step.action_of[c];
    Decision move;
    move.kind = DecisionKind::kMoveTo;
    move.view = target;
    return FinishPending(move);
  }
  step.record.refused_moves.emplace_back(target, std::move(refused));
  step.candidates.erase(step.candidates.begin() + c);
  step.action_of.erase(step.action_of.begin() + c);
  if (!step.gains.empty()) step.gains.erase(step.gains.begin() + c);
  if (step.candidates.empty()) {
    return FinishPending(GiveUp(GiveUpReason::kNoFeasibleAction,
                                "the robot cannot reach any view left to observe (" +
                                    std::to_string(step.record.refused_moves.size()) +
                                    " refused; last: " + step.record.refused_moves.back().second +
                                    ")"));
  }
  return std::nullopt;
}

Decision Recognizer::Select() {
  if (!pending_) throw std::logic_error("Recognizer::Select: no step awaits a choice");
  const Clock::time_point t0 = Clock::now();
  auto timed = [&](Decision d) {
    StepTimings& t = records_.back().timings;
    t.selection_s += Seconds(t0, Clock::now());
    t.total_s = t.perception_s + t.update_s + t.selection_s;
    return d;
  };
  while (true) {
    PendingStep& step = *pending_;
    const PolicyContext context{grid_,  step.candidates, step.gains, visited_,
                                start_, step.view,       params_,    rng_};
    const PolicyChoice choice = policy_->Choose(context);
    step.record.policy_reason = choice.reason;
    if (choice.candidate < 0 || choice.candidate >= static_cast<int>(step.candidates.size())) {
      return timed(FinishPending(GiveUp(GiveUpReason::kNothingInformative, choice.reason)));
    }
    if (std::optional<Decision> d = TryCandidate(choice.candidate)) return timed(std::move(*d));
  }
}

std::optional<Decision> Recognizer::SelectView(const ViewPose& view, std::string reason) {
  if (!pending_) throw std::logic_error("Recognizer::SelectView: no step awaits a choice");
  const Clock::time_point t0 = Clock::now();
  PendingStep& step = *pending_;
  int c = -1;
  for (size_t i = 0; i < step.candidates.size() && c < 0; ++i) {
    if (SameView(grid_[step.candidates[i]], view)) c = static_cast<int>(i);
  }
  if (c < 0) {
    throw std::invalid_argument("the chosen view (θ " + std::to_string(view.base_angle_rad) +
                                ", h " + std::to_string(view.torso_m) +
                                ") is not one of the step's candidates");
  }
  step.record.policy_reason = std::move(reason);
  std::optional<Decision> d = TryCandidate(c);
  StepTimings& t = d ? records_.back().timings : pending_->record.timings;
  t.selection_s += Seconds(t0, Clock::now());
  t.total_s = t.perception_s + t.update_s + t.selection_s;
  return d;
}

}  // namespace vantage::planner
