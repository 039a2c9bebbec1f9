#include "sim/episode/truth_probe.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <map>
#include <set>

#include "planner/decision/prior_witnesses.h"

#include "planner/objects/pose_distance.h"

namespace vantage::sim {
namespace {

using Json = nlohmann::ordered_json;

// The belief search shared by both probes.
void FindNearest(const planner::Hypothesis& truth, const planner::ObjectClass& truth_class,
                 const std::vector<planner::Hypothesis>& belief,
                 const TruthProbeTolerances& tolerances, TruthProbeStep& out) {
  double best_score = std::numeric_limits<double>::infinity();
  double mass = 0.0;
  for (const planner::Hypothesis& h : belief) {
    if (std::isfinite(h.p) && h.p > 0.0) mass += h.p;
  }
  int within_best = -1;
  for (size_t i = 0; i < belief.size(); ++i) {
    const planner::Hypothesis& h = belief[i];
    const bool same_class = h.class_name == truth.class_name;
    const double d = (h.X_WO.translation() - truth.X_WO.translation()).norm();
    const double r =
        same_class
            ? planner::RotationModuloSymmetry(truth_class, truth.X_WO.linear(), h.X_WO.linear())
            : Eigen::AngleAxisd(truth.X_WO.linear().transpose() * h.X_WO.linear()).angle();
    const double score = (same_class ? 0.0 : 1e3) + d + 0.1 * r;
    if (score < best_score) {
      best_score = score;
      out.nearest_index = static_cast<int>(i);
      out.nearest_position_m = d;
      out.nearest_rotation_rad = r;
      out.nearest_same_class = same_class;
    }
    if (same_class && d <= tolerances.position_m && r <= tolerances.rotation_rad) {
      out.generated = true;
      const bool alive = std::isfinite(h.p) && h.p > 0.0;
      if (alive && (within_best < 0 || h.p > belief[within_best].p)) {
        within_best = static_cast<int>(i);
      }
    }
  }
  if (within_best >= 0) {
    const double p = belief[within_best].p;
    int above = 0;
    for (const planner::Hypothesis& h : belief) {
      if (std::isfinite(h.p) && h.p > p) ++above;
    }
    out.rank = above + 1;
    out.p_normalised = mass > 0.0 ? p / mass : 0.0;
  }
}

Json Median(std::vector<double> v) {
  if (v.empty()) return Json(nullptr);
  std::sort(v.begin(), v.end());
  const size_t n = v.size();
  return n % 2 == 1 ? v[n / 2] : 0.5 * (v[n / 2 - 1] + v[n / 2]);
}

}  // namespace

int NearestStablePose(const planner::ObjectClass& object_class, const Eigen::Isometry3d& X_WO) {
  // World up in O: a stable pose's R_PO maps O to the table's P (z up), so up in O is
  // R_PO^T e_z; yaw on the table does not change it.
  const Eigen::Vector3d up_O = X_WO.linear().transpose() * Eigen::Vector3d::UnitZ();
  int best = -1;
  double best_angle = std::numeric_limits<double>::infinity();
  for (size_t s = 0; s < object_class.stable_poses.size(); ++s) {
    const Eigen::Vector3d pose_up_O =
        object_class.stable_poses[s].R_PO.transpose() * Eigen::Vector3d::UnitZ();
    const double angle = std::atan2(up_O.cross(pose_up_O).norm(), up_O.dot(pose_up_O));
    if (angle < best_angle) {
      best_angle = angle;
      best = static_cast<int>(s);
    }
  }
  return best;
}

planner::Hypothesis TruthHypothesis(const planner::ObjectClass& object_class, int class_index,
                                    const Eigen::Isometry3d& X_WO) {
  planner::Hypothesis h;
  h.class_name = object_class.name;
  h.class_index = class_index;
  h.stable_pose_index = NearestStablePose(object_class, X_WO);
  h.X_WO = X_WO;
  h.cloud_W.reserve(object_class.cloud.p_O.size());
  h.normals_W.reserve(object_class.cloud.n_O.size());
  for (const auto& p : object_class.cloud.p_O) h.cloud_W.push_back(X_WO * p);
  for (const auto& n : object_class.cloud.n_O) h.normals_W.push_back(X_WO.linear() * n);
  for (const planner::Grasp& g : object_class.grasps) h.X_WG.push_back(X_WO * g.X_OG);
  h.p = 1.0;
  return h;
}

TruthProbeStep ProbeTruth(const planner::Hypothesis& truth, const planner::ObjectClass& truth_class,
                          const planner::Observation& observation,
                          const std::vector<planner::Hypothesis>& belief,
                          const planner::BeliefParams& params,
                          const TruthProbeTolerances& tolerances, const ScanTruth* scan_truth) {
  TruthProbeStep out;
  planner::BeliefUpdate update = planner::UpdateBelief({truth}, observation, params);
  out.weighed = true;
  out.weight = update.weights.front();
  const planner::WeightRecord& w = out.weight;
  if (scan_truth != nullptr && (w.free_space || w.visibility || w.shape)) {
    // The set the planner filed each observed point in.
    std::set<std::array<double, 3>> table, target, obstacle;
    for (const auto& q : observation.table_W) table.insert({q.x(), q.y(), q.z()});
    for (const auto& q : observation.target_W) target.insert({q.x(), q.y(), q.z()});
    for (const auto& q : observation.obstacle_W) obstacle.insert({q.x(), q.y(), q.z()});
    auto filed = [&](const Eigen::Vector3d& q) -> std::string {
      const std::array<double, 3> k{q.x(), q.y(), q.z()};
      return table.count(k)      ? "table"
             : target.count(k)   ? "target"
             : obstacle.count(k) ? "obstacle"
                                 : "none";
    };
    auto add = [](TruthProbeStep::Witnesses& to, std::map<std::string, int>& counts,
                  const Eigen::Vector3d& p, const std::string& kind, double behind) {
      ++counts[kind];
      if (to.examples_W.size() < 5) {
        to.examples_W.push_back(p);
        to.example_kinds.push_back(kind);
        to.example_behind_m.push_back(behind);
      }
    };
    auto near_kind = [&](const Eigen::Vector3d& p) {
      const std::optional<Eigen::Vector3d> q = scan_truth->nearest(p, params.visibility_radius_m);
      return q ? scan_truth->body_at(*q) + " as " + filed(*q) : std::string("nothing");
    };
    if (w.free_space) {
      std::map<std::string, int> counts;
      for (const planner::FreeSpaceWitness& f :
           planner::FreeSpaceWitnesses(truth, observation, params)) {
        add(out.free_space, counts, f.p_W,
            scan_truth->body_at(f.p_W) + " as " + (f.table ? "table" : "obstacle"), f.behind_m);
      }
      out.free_space.by_kind.assign(counts.begin(), counts.end());
    }
    if (w.visibility) {
      std::map<std::string, int> counts;
      for (const Eigen::Vector3d& p :
           planner::UnexplainedPredictedPoints(truth, observation, params)) {
        add(out.visibility, counts, p, near_kind(p), 0.0);
      }
      out.visibility.by_kind.assign(counts.begin(), counts.end());
    }
    if (w.shape) {
      std::map<std::string, int> counts;
      for (const Eigen::Vector3d& p :
           planner::UnexplainedTargetPoints(truth, observation, params)) {
        add(out.shape, counts, p, scan_truth->body_at(p), 0.0);
      }
      out.shape.by_kind.assign(counts.begin(), counts.end());
    }
  }
  FindNearest(truth, truth_class, belief, tolerances, out);
  return out;
}

TruthProbeStep ProbeTruthWithoutUpdate(const planner::Hypothesis& truth,
                                       const planner::ObjectClass& truth_class,
                                       const std::vector<planner::Hypothesis>& belief,
                                       const TruthProbeTolerances& tolerances) {
  TruthProbeStep out;
  FindNearest(truth, truth_class, belief, tolerances, out);
  return out;
}

Json TruthProbeJson(const TruthProbeStep& s) {
  Json j{{"weighed", s.weighed}};
  if (s.weighed) {
    const planner::WeightRecord& w = s.weight;
    j["fitness_m"] = w.fitness_m;
    j["fitness_weight"] = w.fitness_weight;
    j["weight"] = w.weight;
    j["predicted_visible"] = w.predicted_visible;
    j["observed_points"] = w.observed_points;
    j["priors"] = {{"collision", {{"points", w.collision_points}, {"vetoed", w.collision}}},
                   {"visibility",
                    {{"points", w.unexplained_points},
                     {"fraction", w.unexplained_fraction},
                     {"vetoed", w.visibility}}},
                   {"free_space", {{"points", w.free_space_points}, {"vetoed", w.free_space}}},
                   {"shape",
                    {{"points", w.unexplained_target_points},
                     {"fraction", w.unexplained_target_fraction},
                     {"vetoed", w.shape}}}};
  }
  j["nearest"] = s.nearest_index < 0 ? Json(nullptr)
                                     : Json{{"index", s.nearest_index},
                                            {"same_class", s.nearest_same_class},
                                            {"position_m", s.nearest_position_m},
                                            {"rotation_rad", s.nearest_rotation_rad}};
  auto witnesses = [&](const char* name, const TruthProbeStep::Witnesses& w) {
    if (w.by_kind.empty()) return;
    Json kinds = Json::object();
    for (const auto& [kind, n] : w.by_kind) kinds[kind] = n;
    Json examples = Json::array();
    for (size_t i = 0; i < w.examples_W.size(); ++i) {
      Json e{{"p_W", {w.examples_W[i].x(), w.examples_W[i].y(), w.examples_W[i].z()}},
             {"is", w.example_kinds[i]}};
      if (w.example_behind_m[i] > 0.0) e["behind_m"] = w.example_behind_m[i];
      examples.push_back(e);
    }
    j["witnesses"][name] = {{"by_kind", kinds}, {"examples", examples}};
  };
  witnesses("free_space", s.free_space);
  witnesses("visibility", s.visibility);
  witnesses("shape", s.shape);
  j["generated"] = s.generated;
  j["rank"] = s.rank;
  j["p_normalised"] = s.p_normalised;
  return j;
}

Json TruthProbeSummaryJson(const std::vector<TruthProbeStep>& steps) {
  int views = 0;
  int vetoes[4] = {0, 0, 0, 0};
  int any = 0;
  std::vector<double> fitness_weights;
  bool generated = false;
  for (const TruthProbeStep& s : steps) {
    generated = generated || s.generated;
    if (!s.weighed) continue;
    ++views;
    const planner::WeightRecord& w = s.weight;
    vetoes[0] += w.collision ? 1 : 0;
    vetoes[1] += w.visibility ? 1 : 0;
    vetoes[2] += w.free_space ? 1 : 0;
    vetoes[3] += w.shape ? 1 : 0;
    any += (w.collision || w.visibility || w.free_space || w.shape) ? 1 : 0;
    fitness_weights.push_back(w.fitness_weight);
  }
  const TruthProbeStep* last = steps.empty() ? nullptr : &steps.back();
  return Json{{"views", views},
              {"vetoes",
               {{"collision", vetoes[0]},
                {"visibility", vetoes[1]},
                {"free_space", vetoes[2]},
                {"shape", vetoes[3]},
                {"any", any}}},
              {"fitness_weights", fitness_weights},
              {"median_fitness_weight", Median(fitness_weights)},
              {"generated", generated},
              {"final_rank", last != nullptr ? last->rank : 0},
              {"final_p_normalised", last != nullptr ? last->p_normalised : 0.0}};
}

}  // namespace vantage::sim
