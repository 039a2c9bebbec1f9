#include "planner/decision/record_json.h"

#include <string>

#include "planner/core/pose.h"

namespace vantage::planner {
namespace {

Json WeightJson(const WeightRecord& w) {
  if (!w.weighed) return Json{{"weighed", false}, {"weight", 0.0}};
  return Json{{"fitness_m", w.fitness_m},
              {"fitness_weight", w.fitness_weight},
              {"weight", w.weight},
              {"predicted_visible", w.predicted_visible},
              {"observed_points", w.observed_points},
              {"penalties", w.PenaltyReasons()},
              {"prior_turn_rad", w.prior_turn_rad}};
}

// Per-step tracking (track_hypotheses) and births.
Json TrackingJson(const StepRecord& r) {
  Json moves = Json::array();
  for (const StepRecord::Move& m : r.moves) {
    moves.push_back(
        Json{{"hypothesis", m.index}, {"moved_m", m.moved_m}, {"turned_rad", m.turned_rad}});
  }
  return Json{{"refined", r.tracked}, {"moved", moves}, {"births", r.births}};
}

Json HypothesesJson(const std::vector<HypothesisRecord>& records) {
  Json hypotheses = Json::array();
  for (const HypothesisRecord& h : records) {
    hypotheses.push_back(Json{
        {"class", h.class_name},
        {"stable_pose", h.stable_pose_index},
        {"symmetric_pose", h.symmetric_pose_index},
        {"pose", {{"x", h.pose.x_m}, {"y", h.pose.y_m}, {"z", h.z_m}, {"yaw", h.pose.yaw_rad}}},
        {"p", h.p},
        {"p_normalised", h.p_normalised},
        {"update", WeightJson(h.weight)}});
  }
  return hypotheses;
}

Json RefinementJson(const StepRecord& r) {
  if (!r.refinement_attempted) return Json(nullptr);
  return Json{{"refined", r.refinement.refined},
              {"fitness_before_m", r.refinement.fitness_before_m},
              {"fitness_after_m", r.refinement.fitness_after_m},
              {"moved_m", r.refinement.moved_m},
              {"turned_rad", r.refinement.turned_rad},
              {"reason", r.refinement.reason}};
}

}  // namespace

Json PoseJson(const Eigen::Isometry3d& X) {
  const Eigen::Quaterniond q(X.linear());
  const Eigen::Vector3d t = X.translation();
  return Json{{"position", {t.x(), t.y(), t.z()}},
              {"quaternion_wxyz", {q.w(), q.x(), q.y(), q.z()}},
              {"yaw", YawOf(X.linear())}};
}

Json ViewJson(const ViewPose& v) {
  return Json{{"base_angle_rad", v.base_angle_rad}, {"torso_m", v.torso_m}};
}

Json StepRecordJson(const StepRecord& r) {
  Json actions = Json::array();
  for (const ActionGain& a : r.actions) {
    actions.push_back(Json{{"view", ViewJson(a.view)},
                           {"delta_f", a.gain},
                           {"cost", a.cost},
                           {"delta_f_per_cost", a.gain_per_cost}});
  }
  Json fitness = Json::object();  // -1: the class was not registered (no stable pose fits)
  for (const auto& [name, e] : r.class_fitness_m) fitness[name] = e;
  Json refused = Json::array();
  for (const auto& [view, reason] : r.refused_moves) {
    refused.push_back(Json{{"view", ViewJson(view)}, {"reason", reason}});
  }
  Json grasps = Json::array();
  for (const GraspCandidate& g : r.grasps) {
    grasps.push_back(Json{{"name", g.name}, {"feasible", g.feasible}, {"reason", g.reason}});
  }
  return Json{{"perception",
               {{"status", std::string(ToString(r.perception_status))},
                {"message", r.perception_message},
                {"target_points", r.target_points},
                {"obstacle_points", r.obstacle_points},
                {"primitives", r.primitives},
                {"absorbed_clusters", r.absorbed_clusters},
                {"absorbed_points", r.absorbed_points}}},
              {"class_fitness_m", fitness},
              {"candidate_classes", r.candidate_classes},
              {"tracking", TrackingJson(r)},
              {"belief_updated", r.belief_updated},
              {"mass", r.mass},
              {"f", r.utility},
              {"map_index", r.map_index},
              {"map_probability", r.map_probability},
              {"pose_agreement", r.pose_agreement},
              {"refinement", RefinementJson(r)},
              {"hypotheses", HypothesesJson(r.hypotheses)},
              {"actions", actions},
              {"chosen_action", r.chosen_action},
              {"policy_reason", r.policy_reason},
              {"refused_moves", refused},
              {"grasps", grasps}};
}

Json DecisionJson(const Decision& decision) {
  Json d{{"kind", std::string(ToString(decision.kind))}};
  if (decision.kind == DecisionKind::kGrasp) {
    d["class"] = decision.class_name;
    d["X_WO"] = PoseJson(decision.X_WO);
    d["X_WG"] = PoseJson(decision.X_WG);
    d["grasp"] = decision.grasp_name;
  } else if (decision.kind == DecisionKind::kGiveUp) {
    d["reason"] = std::string(ToString(decision.reason));
    d["message"] = decision.message;
  }
  return d;
}

}  // namespace vantage::planner
