#include "sim/episode/episode.h"

#include <unistd.h>

#include <yaml-cpp/yaml.h>
#include <algorithm>
#include <array>
#include <chrono>
#include <cmath>
#include <future>
#include <iomanip>
#include <map>
#include <memory>
#include <nlohmann/json.hpp>
#include <numbers>
#include <numeric>
#include <ostream>
#include <sstream>
#include <stdexcept>

#include "planner/core/atomic_file.h"
#include "planner/core/pose.h"
#include "planner/core/random.h"
#include "planner/decision/actions.h"
#include "planner/decision/params_yaml.h"
#include "planner/decision/point_grid.h"
#include "planner/decision/policy.h"
#include "planner/decision/recognizer.h"
#include "planner/objects/pose_distance.h"
#include "planner/perception/params.h"
#include "planner/perception/perception.h"
#include "planner/perception/refine.h"
#include "planner/perception/track.h"
#include "sim/core/version.h"
#include "sim/episode/grasp_check.h"
#include "sim/episode/truth_probe.h"
#include "sim/laser/laser.h"
#include "sim/laser/pcd_io.h"
#include "sim/laser/ray_scene.h"
#include "sim/render/image.h"
#include "sim/render/snapshot.h"
#include "sim/world/object_catalog.h"
#include "sim/world/scene_generator.h"
#include "sim/world/world.h"

namespace vantage::sim {
namespace {

using Clock = std::chrono::steady_clock;
using Json = nlohmann::ordered_json;

double Since(Clock::time_point t0) {
  return std::chrono::duration<double>(Clock::now() - t0).count();
}

// splitmix64 of (seed, index): each sweep's noise seed.
std::uint64_t SweepSeed(std::uint64_t seed, int index) {
  return SplitMix64(seed * 0x100000001B3ULL + static_cast<std::uint64_t>(index) + 1);
}

Json PoseJson(const Eigen::Isometry3d& X) {
  const Eigen::Quaterniond q(X.linear());
  const Eigen::Vector3d t = X.translation();
  return Json{{"position", {t.x(), t.y(), t.z()}},
              {"quaternion_wxyz", {q.w(), q.x(), q.y(), q.z()}},
              {"yaw", planner::YawOf(X.linear())}};
}

Json ViewJson(const planner::ViewPose& v) {
  return Json{{"base_angle_rad", v.base_angle_rad}, {"torso_m", v.torso_m}};
}

std::string ViewText(const planner::ViewPose& v) {
  std::ostringstream s;
  s << std::fixed << std::setprecision(3) << "(θ " << v.base_angle_rad << ", h " << v.torso_m
    << ")";
  return s.str();
}

bool Has(const std::vector<std::string>& list, const std::string& item) {
  return std::find(list.begin(), list.end(), item) != list.end();
}

struct LoadedParams {
  planner::PerceptionParams perception;
  planner::DecisionParams decision;
  std::string perception_yaml;  // for the record
};

LoadedParams LoadParams(const std::optional<std::filesystem::path>& file) {
  LoadedParams params;
  if (!file) return params;
  if (!std::filesystem::is_regular_file(*file)) {
    throw std::runtime_error("params file not found: " + file->string());
  }
  YAML::Node root;
  try {
    root = YAML::LoadFile(file->string());
  } catch (const YAML::Exception& e) {
    throw std::runtime_error(file->string() + ": " + e.what());
  }
  if (!root.IsMap()) throw std::runtime_error(file->string() + ": expected a map at the top");
  for (const auto& entry : root) {
    const std::string key = entry.first.as<std::string>();
    if (key == "perception") {
      YAML::Emitter out;
      out << entry.second;
      params.perception =
          planner::PerceptionParamsFromYaml(out.c_str(), file->string() + ": perception");
    } else if (key == "decision") {
      planner::ApplyDecisionYaml(entry.second, file->string() + ": decision", params.decision);
    } else {
      throw std::runtime_error(file->string() + ": unknown key '" + key +
                               "' (known: perception, decision)");
    }
  }
  params.perception_yaml = planner::ToYaml(params.perception);
  return params;
}

Json WeightJson(const planner::WeightRecord& w) {
  if (!w.weighed) return Json{{"weighed", false}, {"weight", 0.0}};
  return Json{{"fitness_m", w.fitness_m},
              {"fitness_weight", w.fitness_weight},
              {"weight", w.weight},
              {"predicted_visible", w.predicted_visible},
              {"observed_points", w.observed_points},
              {"penalties", w.PenaltyReasons()},
              {"prior_turn_rad", w.prior_turn_rad}};
}

Json TrackingJson(const planner::StepRecord& r) {
  Json moves = Json::array();
  for (const planner::StepRecord::Move& m : r.moves) {
    moves.push_back(
        Json{{"hypothesis", m.index}, {"moved_m", m.moved_m}, {"turned_rad", m.turned_rad}});
  }
  return Json{{"refined", r.tracked}, {"moved", moves}, {"births", r.births}};
}

Json StepJson(const planner::StepRecord& r) {
  Json hypotheses = Json::array();
  for (const planner::HypothesisRecord& h : r.hypotheses) {
    hypotheses.push_back(Json{
        {"class", h.class_name},
        {"stable_pose", h.stable_pose_index},
        {"symmetric_pose", h.symmetric_pose_index},
        {"pose", {{"x", h.pose.x_m}, {"y", h.pose.y_m}, {"z", h.z_m}, {"yaw", h.pose.yaw_rad}}},
        {"p", h.p},
        {"p_normalised", h.p_normalised},
        {"update", WeightJson(h.weight)}});
  }
  Json actions = Json::array();
  for (const planner::ActionGain& a : r.actions) {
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
  for (const planner::GraspCandidate& g : r.grasps) {
    grasps.push_back(Json{{"name", g.name}, {"feasible", g.feasible}, {"reason", g.reason}});
  }
  return Json{{"perception",
               {{"status", std::string(planner::ToString(r.perception_status))},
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
              {"refinement", r.refinement_attempted
                                 ? Json{{"refined", r.refinement.refined},
                                        {"fitness_before_m", r.refinement.fitness_before_m},
                                        {"fitness_after_m", r.refinement.fitness_after_m},
                                        {"moved_m", r.refinement.moved_m},
                                        {"turned_rad", r.refinement.turned_rad},
                                        {"reason", r.refinement.reason}}
                                 : Json(nullptr)},
              {"hypotheses", hypotheses},
              {"actions", actions},
              {"chosen_action", r.chosen_action},
              {"policy_reason", r.policy_reason},
              {"refused_moves", refused},
              {"grasps", grasps}};
}

// What the sim knows of a sweep's points (the truth probe's diagnosis): the body each hit,
// looked up by the point's exact coordinates, as segmentation copies them, and the nearest scan
// point. The tables are built at the first question (most steps ask none); `sweep` and `world`
// must outlive the result.
// Only the scan points within 0.6 m of `center_W` are searched (the grid is dense).
ScanTruth MakeScanTruth(const SweepResult& sweep, const World& world, int target_body,
                        const Eigen::Vector3d& center_W) {
  struct Tables {
    std::map<std::array<double, 3>, std::string> body;
    std::vector<Eigen::Vector3d> near;
    std::unique_ptr<planner::decision::PointGrid> grid;
  };
  auto tables = std::make_shared<Tables>();
  auto build = [tables, &sweep, &world, target_body, center_W] {
    if (tables->grid) return;
    std::map<int, std::string> kind_of_body;
    for (const BodyGeometry& b : world.Geometry().bodies) {
      kind_of_body[b.body_id] = b.body_id == target_body      ? "target"
                                : b.kind == BodyKind::kObject ? "object"
                                : b.kind == BodyKind::kTable  ? "table"
                                : b.kind == BodyKind::kRobot  ? "robot"
                                                              : "floor";
    }
    for (size_t i = 0; i < sweep.scan.p_W.size() && i < sweep.hit_body_id.size(); ++i) {
      const Eigen::Vector3d& p = sweep.scan.p_W[i];
      const auto it = kind_of_body.find(sweep.hit_body_id[i]);
      tables->body[{p.x(), p.y(), p.z()}] = it != kind_of_body.end() ? it->second : "unknown";
      if ((p - center_W).norm() < 0.6) tables->near.push_back(p);
    }
    tables->grid = std::make_unique<planner::decision::PointGrid>(tables->near, 0.01);
  };
  ScanTruth truth;
  truth.body_at = [tables, build](const Eigen::Vector3d& q) {
    build();
    const auto it = tables->body.find({q.x(), q.y(), q.z()});
    return it != tables->body.end() ? it->second : std::string("unknown");
  };
  truth.nearest = [tables, build](const Eigen::Vector3d& q,
                                  double radius_m) -> std::optional<Eigen::Vector3d> {
    build();
    const planner::decision::PointGrid::Hit hit = tables->grid->Nearest(q, radius_m);
    if (hit.index < 0) return std::nullopt;
    return tables->near[hit.index];
  };
  return truth;
}

}  // namespace

double RotationErrorModuloSymmetry(const planner::ObjectClass& object_class,
                                   const Eigen::Matrix3d& R_W_true,
                                   const Eigen::Matrix3d& R_W_chosen) {
  return planner::RotationModuloSymmetry(object_class, R_W_true, R_W_chosen);
}

PreparationCache::Entry PreparationCache::Find(const planner::ObjectDatabase& database,
                                               const planner::PerceptionParams& params,
                                               std::launch launch) {
  planner::PerceptionParams keyed = params;
  keyed.threads = 1;
  std::string key = database.dir().string() + "\n" + planner::ToYaml(keyed);
  for (const planner::ObjectClass& c : database.classes()) {
    key += "\n" + c.name + " " + std::to_string(c.cloud.p_O.size());
  }
  const std::lock_guard<std::mutex> lock(*mutex_);
  auto it = entries_.find(key);
  if (it == entries_.end()) {
    // Deferred: the caller of Get prepares it on its own thread (no second thread to wait on).
    Entry entry = std::async(launch, [&database, params] {
                    return std::make_shared<const planner::PreparedDatabase>(
                        planner::PrepareDatabase(database, params));
                  }).share();
    it = entries_.emplace(key, std::move(entry)).first;
  }
  return it->second;
}

void PreparationCache::Start(const planner::ObjectDatabase& database,
                             const planner::PerceptionParams& params) {
  Find(database, params, std::launch::async);
}

const planner::PreparedDatabase& PreparationCache::Get(const planner::ObjectDatabase& database,
                                                       const planner::PerceptionParams& params) {
  return *Find(database, params, std::launch::deferred).get();
}

size_t PreparationCache::size() const {
  const std::lock_guard<std::mutex> lock(*mutex_);
  return entries_.size();
}

namespace {

// The perception parameters of LoadParams with the episode options applied.
void ApplyPerceptionOptions(const EpisodeOptions& options, planner::PerceptionParams& pp) {
  pp.threads = options.threads;
  if (Has(options.ablations, "no-symmetry")) pp.symmetric_poses = 1;
}

}  // namespace

planner::PerceptionParams EpisodePerceptionParams(const EpisodeOptions& options) {
  planner::PerceptionParams pp = LoadParams(options.params_file).perception;
  ApplyPerceptionOptions(options, pp);
  return pp;
}

std::function<std::string(const World&, const std::string&)> GraspableTargetCondition(
    const planner::ObjectDatabase& database, const Pr2Model& pr2, const EpisodeOptions& options) {
  const planner::GraspParams filter = LoadParams(options.params_file).decision.grasp;
  return [&database, &pr2, filter](const World& world, const std::string& target) -> std::string {
    for (const ObjectState& o : world.Objects()) {
      if (o.name != target) continue;
      const planner::ObjectClass& object_class = database.Find(o.class_name);
      const GraspChecker checker(world.Geometry(), pr2);
      if (!FeasibleTrueGrasps(checker, object_class, o.X_WO, target, world.scene().table.height_m,
                              filter, /*max_count=*/1)
               .empty()) {
        return "";
      }
      return "no grasp of " + target + " (" + o.class_name +
             ") is feasible at its resting pose, even knowing it";
    }
    return "no object named '" + target + "'";
  };
}

EpisodeSummary RunEpisode(const Scene& scene, const EpisodeOptions& options,
                          const planner::ObjectDatabase& database, const Pr2Model& pr2,
                          std::ostream* log) {
  const auto t_start = Clock::now();
  // --- inputs ----------------------------------------------------------------------------
  std::unique_ptr<planner::Policy> policy = planner::MakePolicy(options.policy);
  if (!policy) {
    std::string known;
    for (const std::string& n : planner::PolicyNames()) known += (known.empty() ? "" : ", ") + n;
    throw std::runtime_error("unknown policy '" + options.policy + "' (known: " + known + ")");
  }
  for (const std::string& a : options.ablations) {
    if (std::find(std::begin(kAblations), std::end(kAblations), a) == std::end(kAblations)) {
      throw std::runtime_error("unknown ablation '" + a +
                               "' (known: oracle-segmentation, no-priors, no-symmetry)");
    }
  }
  if (scene.target.empty()) throw std::runtime_error("the scene names no target object");
  std::error_code ec;
  std::filesystem::create_directories(options.out_dir, ec);
  if (ec || ::access(options.out_dir.c_str(), W_OK) != 0) {
    throw std::runtime_error("cannot write to output directory " + options.out_dir.string() +
                             (ec ? ": " + ec.message() : std::string(": not writable")));
  }
  LoadedParams params = LoadParams(options.params_file);
  planner::PerceptionParams& pp = params.perception;
  planner::DecisionParams& dp = params.decision;
  ApplyPerceptionOptions(options, pp);
  dp.num_threads = options.threads;
  dp.seed = scene.seed;
  if (options.max_observations > 0) dp.max_observations = options.max_observations;
  if (Has(options.ablations, "no-priors")) dp.belief.use_priors = false;
  const bool oracle = Has(options.ablations, "oracle-segmentation");
  const LaserParams laser = LaserPreset(options.laser_preset);
  // The database preparation (registration's features and tables, ~0.3 s on 2 threads) runs
  // while the world is built, the first scan swept and segmented; the first registration waits
  // for it. A shared cache that holds the entry already answers at once.
  PreparationCache own_preparations;
  PreparationCache& preparations =
      options.preparations != nullptr ? *options.preparations : own_preparations;
  preparations.Start(database, pp);

  // --- world -----------------------------------------------------------------------------
  Json timings;
  auto t0 = Clock::now();
  std::optional<ObjectCatalog> own_catalog;
  if (options.catalog == nullptr) own_catalog = ObjectCatalog::FromDatabase(database);
  const ObjectCatalog& catalog = options.catalog != nullptr ? *options.catalog : *own_catalog;
  WorldOptions world_options;
  if (options.settle_timeout_s > 0.0) world_options.settle_timeout_s = options.settle_timeout_s;
  World world = World::Build(scene, catalog, pr2, world_options);
  timings["settle_s"] = Since(t0);
  const std::vector<ObjectState> objects = world.Objects();
  const auto truth_it = std::find_if(objects.begin(), objects.end(),
                                     [&](const ObjectState& o) { return o.name == scene.target; });
  if (truth_it == objects.end()) {
    throw std::runtime_error("scene target '" + scene.target + "' is not an object of the scene");
  }
  const ObjectState truth = *truth_it;
  const auto [visible_hits, alone_hits] =
      TargetVisibility(world, scene.target, laser, options.threads);
  const double visible_fraction =
      alone_hits > 0 ? static_cast<double>(visible_hits) / alone_hits : 0.0;
  const planner::ObjectClass& truth_class = database.Find(truth.class_name);
  // Whether the episode can be won at all: a grasp an oracle knowing the pose could take.
  const auto t_scoring = Clock::now();
  // The static bodies as the episode starts; the final grasp check reuses them while no object
  // has moved (the robot never touches them, but that is checked, not assumed).
  const GraspChecker start_checker(world.Geometry(), pr2);
  const std::vector<std::string> oracle_grasp =
      FeasibleTrueGrasps(start_checker, truth_class, truth.X_WO, scene.target, scene.table.height_m,
                         dp.grasp, /*max_count=*/1);
  double scoring_s = Since(t_scoring);

  // The planner's sensor rig, from the robot model (the planner never reads the URDF).
  const Eigen::Vector3d p_BL = pr2.X_BL(0.0, 0.0).translation();
  dp.rig.base_circle_radius_m = world.ring_radius_m();
  dp.rig.laser_forward_m = p_BL.x();
  dp.rig.laser_lateral_m = p_BL.y();
  dp.rig.laser_height_m = p_BL.z();

  // --- the loop --------------------------------------------------------------------------
  double scan_s = 0.0, render_s = 0.0;
  std::vector<int> labels;  // oracle segmentation: per point of the current scan
  struct SweepInfo {
    int points = 0, target_points = 0, self_hits = 0;
    double duration_s = 0.0;
  };
  int target_body = -1;
  std::vector<int> object_label_of_body;
  auto sweep = [&](int index, SweepInfo& info) {
    const auto ts = Clock::now();
    const WorldGeometry geometry = world.Geometry();
    if (object_label_of_body.empty()) {
      int next_obstacle = 2;
      for (const BodyGeometry& b : geometry.bodies) {
        const auto id = static_cast<std::size_t>(b.body_id);
        if (object_label_of_body.size() <= id) object_label_of_body.resize(id + 1, 0);
        if (b.kind == BodyKind::kObject) {
          if (b.name == scene.target) {
            target_body = b.body_id;
            object_label_of_body[id] = 1;
          } else {
            object_label_of_body[id] = next_obstacle++;
          }
        }
      }
    }
    std::vector<Eigen::Isometry3d> X_WL;
    for (double tilt : TiltAngles(laser)) X_WL.push_back(world.LaserPose(world.view(), tilt));
    const RayScene rays(geometry);
    SweepResult result =
        Sweep(rays, geometry, laser, X_WL, SweepSeed(scene.seed, index), options.threads);
    result.scan.view = world.view();
    labels.assign(result.hit_body_id.size(), 0);
    info = SweepInfo{};
    for (std::size_t i = 0; i < result.hit_body_id.size(); ++i) {
      const auto id = static_cast<std::size_t>(result.hit_body_id[i]);
      labels[i] = id < object_label_of_body.size() ? object_label_of_body[id] : 0;
      if (result.hit_body_id[i] == target_body) ++info.target_points;
    }
    info.points = static_cast<int>(result.scan.p_W.size());
    info.self_hits = result.self_hits;
    info.duration_s = result.duration_s;
    scan_s += Since(ts);
    return result;
  };

  SweepInfo info;
  SweepResult current = sweep(0, info);
  if (info.target_points == 0) {
    throw std::runtime_error("target '" + scene.target +
                             "' is hidden completely from the start view " +
                             ViewText(world.view()) + ": no laser point hit it");
  }
  Eigen::Vector3d hint_W = Eigen::Vector3d::Zero();
  for (std::size_t i = 0; i < current.hit_body_id.size(); ++i) {
    if (current.hit_body_id[i] == target_body) hint_W += current.scan.p_W[i];
  }
  hint_W /= info.target_points;
  const int first_target_points = info.target_points;

  planner::PerceptionFunctions perception;
  perception.segment = [&](const planner::Scan& scan, const Eigen::Vector3d& hint) {
    return oracle ? planner::SegmentWithLabels(scan, labels, pp) : planner::Segment(scan, hint, pp);
  };
  perception.hypothesize = [&](const planner::Observation& observation) {
    return planner::GenerateHypotheses(observation, database, preparations.Get(database, pp), pp);
  };
  perception.refine = [&](const planner::Hypothesis& h, const planner::Observation& observation,
                          double max_move_m, double max_turn_rad) {
    return planner::RefineHypothesis(h, observation, database.classes(),
                                     preparations.Get(database, pp), pp, max_move_m, max_turn_rad);
  };
  perception.track = [&](const std::vector<planner::Hypothesis>& belief,
                         const std::vector<int>& which,
                         const std::vector<Eigen::Isometry3d>& born_W,
                         const planner::Observation& observation, double max_move_m,
                         double max_turn_rad) {
    return planner::TrackHypotheses(belief, which, born_W, observation, database.classes(),
                                    preparations.Get(database, pp), pp, max_move_m, max_turn_rad);
  };
  const std::string policy_name = policy->name();
  // The truth probe's hypothesis (never given to the planner).
  const auto truth_class_it =
      std::find_if(database.classes().begin(), database.classes().end(),
                   [&](const planner::ObjectClass& c) { return c.name == truth.class_name; });
  const planner::Hypothesis truth_hypothesis = TruthHypothesis(
      truth_class, static_cast<int>(truth_class_it - database.classes().begin()), truth.X_WO);
  std::vector<TruthProbeStep> probes;
  planner::Recognizer recognizer(database.classes(), hint_W, dp, std::move(policy), perception);
  // A view the robot cannot drive to (it would hit an object on the way) is not chosen: the
  // policy picks again among the others (the step records the refused ones).
  recognizer.SetMoveCheck([&world](const planner::ViewPose& to) {
    const MoveResult check = world.CheckMove(to);
    return check.ok ? std::string() : check.reason;
  });

  std::unique_ptr<SnapshotRenderer> renderer;
  Json steps = Json::array();
  Json step_timings = Json::array();  // wall times per step: kept out of `steps` (determinism)
  double cost_theta = 0.0, cost_h = 0.0, cost_0 = 0.0, motion_s = 0.0, sweep_s = 0.0;
  double perception_s = 0.0, decision_s = 0.0;  // step 0's perception waits for the preparation
  planner::Decision decision;
  std::string outcome, reason;
  std::string reason_kind;  // a stable category of the reason (no numbers): what campaigns group
  for (int k = 0;; ++k) {
    sweep_s += info.duration_s;
    const planner::ViewPose view = world.view();
    decision = recognizer.Step(current.scan, view);
    const planner::StepRecord& record = recognizer.records().back();
    perception_s += record.timings.perception_s;
    decision_s += record.timings.update_s + record.timings.selection_s;
    step_timings.push_back({{"index", k},
                            {"perception_s", record.timings.perception_s},
                            {"update_s", record.timings.update_s},
                            {"selection_s", record.timings.selection_s}});
    Json step = StepJson(record);
    Json head{{"index", k},
              {"view", ViewJson(view)},
              {"scan",
               {{"points", info.points},
                {"target_points", info.target_points},
                {"self_hits", info.self_hits},
                {"sweep_s", info.duration_s}}}};
    head.update(step);
    head["decision"] = std::string(planner::ToString(decision.kind));
    const planner::Observation* observed = recognizer.last_observation();
    const ScanTruth scan_truth =
        MakeScanTruth(current, world, target_body, truth.X_WO.translation());
    probes.push_back(
        record.belief_updated && observed != nullptr
            ? ProbeTruth(truth_hypothesis, truth_class, *observed, recognizer.belief(),
                         recognizer.params().belief, {}, &scan_truth)
            : ProbeTruthWithoutUpdate(truth_hypothesis, truth_class, recognizer.belief()));
    head["truth_probe"] = TruthProbeJson(probes.back());

    if (options.clouds) {
      WriteLabeledPcd(options.out_dir / ("step_" + std::to_string(k) + ".pcd"), current.scan,
                      current.hit_body_id);
    }
    if (options.snapshots) {
      const auto tr = Clock::now();
      if (!renderer) {
        renderer = std::make_unique<SnapshotRenderer>(options.snapshot_width_px,
                                                      options.snapshot_height_px);
      }
      const WorldGeometry geometry = world.Geometry();
      SnapshotOverlays overlays;
      overlays.points_W = current.scan.p_W;
      for (int id : current.hit_body_id) overlays.point_is_target.push_back(id == target_body);
      overlays.sensor_origins_W.push_back(current.scan.origin_W.front());
      if (const planner::Observation* observation = recognizer.last_observation()) {
        overlays.obstacles = observation->primitives;
      }
      for (const planner::Hypothesis& h : recognizer.belief()) {
        if (h.p <= 0.0) continue;
        overlays.hypotheses.push_back({h, catalog.Find(h.class_name).mesh});
      }
      WritePng(options.out_dir / ("step_" + std::to_string(k) + ".png"),
               renderer->Render(geometry, OverviewCamera(geometry), overlays));
      render_s += Since(tr);
    }

    if (log != nullptr) {
      *log << "step " << k << "  view " << ViewText(view) << "  points " << info.points
           << " (target " << info.target_points << ")  hypotheses " << record.hypotheses.size()
           << "  f " << std::fixed << std::setprecision(3) << record.utility << "  → "
           << planner::ToString(decision.kind);
      if (decision.kind == planner::DecisionKind::kMoveTo) *log << " " << ViewText(decision.view);
      *log << "\n";
    }

    if (decision.kind != planner::DecisionKind::kMoveTo) {
      steps.push_back(head);
      break;
    }
    // Drive there: the cost of eq. 10 and the simulated duration.
    const double d_theta =
        std::abs(planner::AngleDifference(decision.view.base_angle_rad, view.base_angle_rad));
    const double d_h = std::abs(decision.view.torso_m - view.torso_m);
    const MoveResult move = world.MoveTo(decision.view);
    head["move"] = {{"to", ViewJson(decision.view)},
                    {"ok", move.ok},
                    {"duration_s", move.duration_s},
                    {"reason", move.reason},
                    {"cost",
                     {{"theta", dp.cost.c_theta_per_rad * d_theta},
                      {"h", dp.cost.c_h_per_m * d_h},
                      {"c0", dp.cost.c_0},
                      {"total", planner::ActionCost(view, decision.view, dp.cost)}}}};
    steps.push_back(head);
    if (!move.ok) {
      outcome = "gave_up";
      reason = "the sim refused the move to " + ViewText(decision.view) + ": " + move.reason;
      reason_kind = "move_refused";
      break;
    }
    cost_theta += dp.cost.c_theta_per_rad * d_theta;
    cost_h += dp.cost.c_h_per_m * d_h;
    cost_0 += dp.cost.c_0;
    motion_s += move.duration_s;
    current = sweep(k + 1, info);
  }

  // --- scoring ---------------------------------------------------------------------------
  Json score;
  if (outcome.empty() && decision.kind == planner::DecisionKind::kGiveUp) {
    outcome =
        decision.reason == planner::GiveUpReason::kBudgetExhausted ? "budget_exhausted" : "gave_up";
    reason = std::string(planner::ToString(decision.reason)) + ": " + decision.message;
    reason_kind = std::string(planner::ToString(decision.reason));
  } else if (outcome.empty()) {  // kGrasp
    const bool class_right = decision.class_name == truth.class_name;
    score["class_right"] = class_right;
    if (!class_right) {
      outcome = "wrong_class";
      reason = "chose " + decision.class_name + ", the target is a " + truth.class_name;
      reason_kind = "wrong_class";
    } else {
      const double translation_m = (decision.X_WO.translation() - truth.X_WO.translation()).norm();
      const double rotation_rad =
          RotationErrorModuloSymmetry(truth_class, truth.X_WO.linear(), decision.X_WO.linear());
      const ScoringParams tolerances;
      score["translation_error_m"] = translation_m;
      score["rotation_error_rad"] = rotation_rad;
      if (translation_m > tolerances.max_translation_error_m ||
          rotation_rad > tolerances.max_yaw_error_rad) {
        std::ostringstream s;
        s << std::fixed << std::setprecision(3) << "pose off by " << translation_m * 100.0
          << " cm and " << rotation_rad * 180.0 / std::numbers::pi
          << "° modulo symmetry (tolerance 2 cm, 15°)";
        outcome = "wrong_pose";
        reason = s.str();
        const bool off_m = translation_m > tolerances.max_translation_error_m;
        const bool off_rad = rotation_rad > tolerances.max_yaw_error_rad;
        reason_kind =
            off_m && off_rad ? "position_and_rotation" : (off_m ? "position" : "rotation");
      } else {
        const auto grasp_it =
            std::find_if(truth_class.grasps.begin(), truth_class.grasps.end(),
                         [&](const planner::Grasp& g) { return g.name == decision.grasp_name; });
        const double opening = grasp_it != truth_class.grasps.end() ? grasp_it->opening_m : 0.09;
        const auto t_check = Clock::now();
        const std::vector<ObjectState> now = world.Objects();
        const bool unmoved =
            std::equal(now.begin(), now.end(), objects.begin(), objects.end(),
                       [](const ObjectState& a, const ObjectState& b) {
                         return a.name == b.name && a.X_WO.matrix() == b.X_WO.matrix();
                       });
        std::optional<GraspChecker> moved_checker;
        if (!unmoved) moved_checker.emplace(world.Geometry(), pr2);
        const GraspCheck check =
            (unmoved ? start_checker : *moved_checker).Check(decision.X_WG, opening, scene.target);
        scoring_s += Since(t_check);
        score["grasp"] = {{"name", decision.grasp_name},
                          {"opening_m", opening},
                          {"feasible", check.feasible},
                          {"collisions", check.collisions},
                          {"left_finger_contact", check.left_finger_contact},
                          {"right_finger_contact", check.right_finger_contact}};
        outcome = check.feasible ? "success" : "infeasible_grasp";
        reason = check.reason;
        if (!check.feasible) {
          reason_kind = check.collisions.empty() ? "no_finger_contact" : "gripper_collision";
        }
      }
    }
  }

  // --- episode.json ----------------------------------------------------------------------
  const int observations = static_cast<int>(recognizer.records().size());
  const double cost_total = cost_theta + cost_h + cost_0;
  Json j;
  j["schema"] = kEpisodeSchema;
  j["inputs"] = {{"scene", options.scene_name},
                 {"seed", scene.seed},
                 {"objects", scene.objects.size()},
                 {"target", scene.target},
                 {"policy", policy_name},
                 {"ablations", options.ablations},
                 {"max_observations", dp.max_observations},
                 {"laser_preset", laser.preset},
                 {"utility_threshold", dp.utility_threshold},
                 {"cost",
                  {{"c_theta_per_rad", dp.cost.c_theta_per_rad},
                   {"c_h_per_m", dp.cost.c_h_per_m},
                   {"c_0", dp.cost.c_0}}},
                 {"perception_params", params.perception_yaml},
                 {"decision_params", planner::ToYaml(dp)},
                 {"versions", {{"vantage", VANTAGE_VERSION_STRING}, {"bullet", BulletVersion()}}}};
  j["truth"] = {{"target", truth.name},
                {"class", truth.class_name},
                {"X_WO", PoseJson(truth.X_WO)},
                {"first_scan_target_points", first_target_points},
                {"visible_fraction", visible_fraction},
                {"oracle_graspable", !oracle_grasp.empty()},
                {"oracle_grasp", oracle_grasp.empty() ? Json(nullptr) : Json(oracle_grasp.front())},
                {"objects", Json::array()}};
  for (const ObjectState& o : objects) {
    j["truth"]["objects"].push_back(
        Json{{"name", o.name}, {"class", o.class_name}, {"X_WO", PoseJson(o.X_WO)}});
  }
  j["truth_probe"] = TruthProbeSummaryJson(probes);
  j["steps"] = steps;
  Json d{{"kind", std::string(planner::ToString(decision.kind))}};
  if (decision.kind == planner::DecisionKind::kGrasp) {
    d["class"] = decision.class_name;
    d["X_WO"] = PoseJson(decision.X_WO);
    d["X_WG"] = PoseJson(decision.X_WG);
    d["grasp"] = decision.grasp_name;
  } else if (decision.kind == planner::DecisionKind::kGiveUp) {
    d["reason"] = std::string(planner::ToString(decision.reason));
    d["message"] = decision.message;
  }
  j["decision"] = d;
  j["result"] = {
      {"outcome", outcome}, {"reason", reason}, {"reason_kind", reason_kind}, {"score", score}};
  j["totals"] = {
      {"observations", observations},
      {"cost", {{"total", cost_total}, {"theta", cost_theta}, {"h", cost_h}, {"c0", cost_0}}},
      {"robot_time_s", motion_s + sweep_s},
      {"motion_s", motion_s},
      {"sweep_s", sweep_s}};
  timings["scan_s"] = scan_s;
  timings["perception_s"] = perception_s;
  timings["decision_s"] = decision_s;
  timings["render_s"] = render_s;
  timings["scoring_s"] = scoring_s;
  timings["total_s"] = Since(t_start);
  timings["threads"] = options.threads;
  timings["steps"] = step_timings;
  j["timings"] = timings;

  EpisodeSummary summary;
  summary.outcome = outcome;
  summary.reason = reason;
  summary.observations = observations;
  summary.cost = cost_total;
  summary.robot_time_s = motion_s + sweep_s;
  summary.episode_json = options.out_dir / "episode.json";
  WriteFileAtomically(summary.episode_json, j.dump(2) + "\n");
  if (log != nullptr) {
    *log << "result " << outcome << (reason.empty() ? "" : " (" + reason + ")") << "  observations "
         << observations << "  cost " << std::fixed << std::setprecision(3) << cost_total
         << "  robot time " << std::setprecision(1) << summary.robot_time_s << " s  wall "
         << Since(t_start) << " s\n";
  }
  return summary;
}

}  // namespace vantage::sim
