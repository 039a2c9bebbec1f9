#include "sim/episode/episode.h"

#include <unistd.h>

#include <algorithm>
#include <array>
#include <chrono>
#include <cmath>
#include <iomanip>
#include <map>
#include <memory>
#include <numbers>
#include <ostream>
#include <sstream>
#include <stdexcept>

#include "common/atomic_file.h"
#include "common/point_grid.h"
#include "common/random.h"
#include "planner/decision/record_json.h"
#include "planner/planner.h"
#include "sim/core/version.h"
#include "sim/episode/grasp_check.h"
#include "sim/episode/truth_probe.h"
#include "sim/laser/laser.h"
#include "sim/laser/ray_scene.h"
#include "sim/render/image.h"
#include "sim/render/snapshot.h"
#include "sim/world/object_catalog.h"
#include "sim/world/scene_generator.h"
#include "sim/world/world.h"

namespace vantage::sim {
namespace {

using Clock = std::chrono::steady_clock;
using planner::Json;

double Since(Clock::time_point t0) {
  return std::chrono::duration<double>(Clock::now() - t0).count();
}

// splitmix64 of (seed, index): each sweep's noise seed.
std::uint64_t SweepSeed(std::uint64_t seed, int index) {
  return common::SplitMix64(seed * 0x100000001B3ULL + static_cast<std::uint64_t>(index) + 1);
}

std::string ViewText(const planner::ViewPose& v) {
  std::ostringstream s;
  s << std::fixed << std::setprecision(3) << "(θ " << v.base_angle_rad << ", h " << v.torso_m
    << ")";
  return s.str();
}

planner::PlannerParams LoadedParams(const EpisodeOptions& options) {
  return options.params ? *options.params : planner::LoadPlannerParams(options.params_file);
}

Json RecognitionJson(const Recognition& r) {
  auto number = [](double v) { return std::isfinite(v) ? Json(v) : Json(nullptr); };
  return Json{{"source", r.source},
              {"class", r.source == "none" ? Json(nullptr) : Json(r.class_name)},
              {"class_right", r.class_right},
              {"translation_error_m", number(r.translation_error_m)},
              {"rotation_error_rad", number(r.rotation_error_rad)}};
}

Json SceneGenerationJson(const SceneRejections& g) {
  return Json{{"draws", g.draws},
              {"start_views", g.views},
              {"did_not_settle", g.did_not_settle},
              {"target_out_of_band", g.target_out_of_band},
              {"target_refused", g.target_refused},
              {"start_view_blocked", g.start_view_blocked},
              {"start_view_collisions", g.start_view_collisions},
              {"ring_collisions", g.ring_collisions}};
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
    std::unique_ptr<common::PointGrid> grid;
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
    tables->grid = std::make_unique<common::PointGrid>(tables->near, 0.01, common::kManyQueries);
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
    const common::PointGrid::Hit hit = tables->grid->Nearest(q, radius_m);
    if (hit.index < 0) return std::nullopt;
    return tables->near[hit.index];
  };
  return truth;
}

}  // namespace

std::string_view ToString(Outcome outcome) {
  switch (outcome) {
    case Outcome::kSuccess:
      return "success";
    case Outcome::kWrongClass:
      return "wrong_class";
    case Outcome::kWrongPose:
      return "wrong_pose";
    case Outcome::kInfeasibleGrasp:
      return "infeasible_grasp";
    case Outcome::kGaveUp:
      return "gave_up";
    case Outcome::kBudgetExhausted:
      return "budget_exhausted";
  }
  return "unknown";
}

std::string ToString(ReasonKind kind, planner::GiveUpReason give_up) {
  switch (kind) {
    case ReasonKind::kNone:
      return "";
    case ReasonKind::kMoveRefused:
      return "move_refused";
    case ReasonKind::kGaveUp:
      return std::string(planner::ToString(give_up));
    case ReasonKind::kWrongClass:
      return "wrong_class";
    case ReasonKind::kPosition:
      return "position";
    case ReasonKind::kRotation:
      return "rotation";
    case ReasonKind::kPositionAndRotation:
      return "position_and_rotation";
    case ReasonKind::kNoFingerContact:
      return "no_finger_contact";
    case ReasonKind::kGripperCollision:
      return "gripper_collision";
  }
  return "unknown";
}

double RotationErrorModuloSymmetry(const planner::ObjectClass& object_class,
                                   const Eigen::Matrix3d& R_W_true,
                                   const Eigen::Matrix3d& R_W_chosen) {
  return planner::RotationModuloSymmetry(object_class, R_W_true, R_W_chosen);
}

std::optional<PoseEstimate> EstimateAtStop(const planner::Decision& decision,
                                           const std::vector<planner::Hypothesis>& belief) {
  if (decision.kind == planner::DecisionKind::kGrasp) {
    return PoseEstimate{"grasp", decision.class_name, decision.X_WO};
  }
  const int map = planner::MostProbable(belief);
  if (map < 0) return std::nullopt;
  const planner::Hypothesis& h = belief[static_cast<std::size_t>(map)];
  return PoseEstimate{"belief", h.class_name, h.X_WO};
}

Recognition ScoreRecognition(const planner::ObjectClass& truth_class,
                             const Eigen::Isometry3d& X_WO_true,
                             const std::optional<PoseEstimate>& estimate,
                             const ScoringParams& tolerances) {
  Recognition r;
  if (!estimate) return r;
  r.source = estimate->source;
  r.class_name = estimate->class_name;
  r.class_right = estimate->class_name == truth_class.name;
  if (!r.class_right) return r;
  r.translation_error_m = (estimate->X_WO.translation() - X_WO_true.translation()).norm();
  r.rotation_error_rad =
      RotationErrorModuloSymmetry(truth_class, X_WO_true.linear(), estimate->X_WO.linear());
  r.recognized = r.translation_error_m <= tolerances.max_translation_error_m &&
                 r.rotation_error_rad <= tolerances.max_yaw_error_rad;
  return r;
}

planner::PerceptionParams EpisodePerceptionParams(const EpisodeOptions& options) {
  planner::RunSettings settings;
  settings.threads = options.threads;
  settings.ablations = options.ablations;
  return planner::ApplyRunSettings(LoadedParams(options), settings).perception;
}

planner::DecisionParams EpisodeDecisionParams(const EpisodeOptions& options) {
  return LoadedParams(options).decision;
}

std::function<std::string(const World&, const std::string&)> GraspableTargetCondition(
    const planner::ObjectDatabase& database, const Pr2Model& pr2, const EpisodeOptions& options) {
  const planner::GraspParams filter = LoadedParams(options).decision.grasp;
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

// --- inputs --------------------------------------------------------------------------------

Episode::Episode(const Scene& scene, EpisodeOptions options,
                 const planner::ObjectDatabase& database, const Pr2Model& pr2, std::ostream* log)
    : t_start_(Clock::now()),
      scene_(scene),
      options_(std::move(options)),
      database_(database),
      pr2_(pr2),
      log_(log) {
  policy_ =
      options_.make_policy ? options_.make_policy() : planner::MakeNamedPolicy(options_.policy);
  if (!policy_) throw std::runtime_error("the policy factory made no policy");
  planner::RunSettings settings;
  settings.ablations = options_.ablations;
  if (scene_.target.empty()) throw std::runtime_error("the scene names no target object");
  if (!options_.out_dir.empty()) {
    std::error_code ec;
    std::filesystem::create_directories(options_.out_dir, ec);
    if (ec || ::access(options_.out_dir.c_str(), W_OK) != 0) {
      throw std::runtime_error("cannot write to output directory " + options_.out_dir.string() +
                               (ec ? ": " + ec.message() : std::string(": not writable")));
    }
  }
  loaded_ = LoadedParams(options_);
  settings.threads = options_.threads;
  settings.seed = scene_.seed;
  settings.max_observations = options_.max_observations;
  params_ = planner::ApplyRunSettings(loaded_, settings);
  oracle_ = settings.Has(planner::Ablation::kOracleSegmentation);
  laser_ = LaserPreset(options_.laser_preset);
  policy_name_ = policy_->name();
  // The database preparation (registration's features and tables, ~0.3 s on 2 threads) runs
  // while the world is built, the first scan swept and segmented; the first registration waits
  // for it. A shared cache that holds the entry already answers at once.
  preparations_ = options_.preparations != nullptr ? options_.preparations : &own_preparations_;
  preparations_->Start(database_, params_.perception);
}

Episode::~Episode() = default;

// --- world set-up --------------------------------------------------------------------------

void Episode::SetUpWorld() {
  const auto t0 = Clock::now();
  if (options_.catalog == nullptr) own_catalog_ = ObjectCatalog::FromDatabase(database_);
  catalog_ = options_.catalog != nullptr ? options_.catalog : &*own_catalog_;
  WorldOptions world_options;
  if (options_.settle_timeout_s > 0.0) world_options.settle_timeout_s = options_.settle_timeout_s;
  world_.emplace(World::Build(scene_, *catalog_, pr2_, world_options));
  settle_s_ = Since(t0);
  objects_ = world_->Objects();
  const auto truth_it = std::find_if(objects_.begin(), objects_.end(),
                                     [&](const ObjectState& o) { return o.name == scene_.target; });
  if (truth_it == objects_.end()) {
    throw std::runtime_error("scene target '" + scene_.target + "' is not an object of the scene");
  }
  truth_ = *truth_it;
  const auto [visible_hits, alone_hits] =
      TargetVisibility(*world_, scene_.target, laser_, options_.threads);
  visible_fraction_ = alone_hits > 0 ? static_cast<double>(visible_hits) / alone_hits : 0.0;
  truth_class_ = &database_.Find(truth_.class_name);
  const auto& classes = database_.classes();
  const auto class_it = std::find_if(classes.begin(), classes.end(),
                                     [&](const auto& c) { return c.name == truth_.class_name; });
  truth_hypothesis_ =
      TruthHypothesis(*truth_class_, static_cast<int>(class_it - classes.begin()), truth_.X_WO);
  // Whether the episode can be won at all: a grasp an oracle knowing the pose could take.
  const auto t_scoring = Clock::now();
  // The static bodies as the episode starts; the final grasp check reuses them while no object
  // has moved (the robot never touches them, but that is checked, not assumed).
  start_checker_.emplace(world_->Geometry(), pr2_);
  oracle_grasp_ = FeasibleTrueGrasps(*start_checker_, *truth_class_, truth_.X_WO, scene_.target,
                                     scene_.table.height_m, params_.decision.grasp,
                                     /*max_count=*/1);
  scoring_s_ = Since(t_scoring);

  // The planner's sensor rig, from the robot model (the planner never reads the URDF).
  const Eigen::Vector3d p_BL = pr2_.X_BL(0.0, 0.0).translation();
  rig_.base_circle_radius_m = world_->ring_radius_m();
  rig_.laser_forward_m = p_BL.x();
  rig_.laser_lateral_m = p_BL.y();
  rig_.laser_height_m = p_BL.z();
}

// --- the laser rig's sweep -----------------------------------------------------------------

SweepResult Episode::Sweep(int index) {
  const auto ts = Clock::now();
  const WorldGeometry geometry = world_->Geometry();
  if (object_label_of_body_.empty()) {
    int next_obstacle = 2;
    for (const BodyGeometry& b : geometry.bodies) {
      const auto id = static_cast<std::size_t>(b.body_id);
      if (object_label_of_body_.size() <= id) object_label_of_body_.resize(id + 1, 0);
      if (b.kind == BodyKind::kObject) {
        if (b.name == scene_.target) {
          target_body_ = b.body_id;
          object_label_of_body_[id] = 1;
        } else {
          object_label_of_body_[id] = next_obstacle++;
        }
      }
    }
  }
  std::vector<Eigen::Isometry3d> X_WL;
  for (double tilt : TiltAngles(laser_)) X_WL.push_back(world_->LaserPose(world_->view(), tilt));
  const RayScene rays(geometry);
  SweepResult result = vantage::sim::Sweep(rays, geometry, laser_, X_WL,
                                           SweepSeed(scene_.seed, index), options_.threads);
  result.scan.view = world_->view();
  labels_.assign(result.hit_body_id.size(), 0);
  info_ = SweepInfo{};
  for (std::size_t i = 0; i < result.hit_body_id.size(); ++i) {
    const auto id = static_cast<std::size_t>(result.hit_body_id[i]);
    labels_[i] = id < object_label_of_body_.size() ? object_label_of_body_[id] : 0;
    if (result.hit_body_id[i] == target_body_) ++info_.target_points;
  }
  info_.points = static_cast<int>(result.scan.p_W.size());
  info_.self_hits = result.self_hits;
  info_.duration_s = result.duration_s;
  scan_s_ += Since(ts);
  return result;
}

// --- the closed loop -----------------------------------------------------------------------

void Episode::Reset() {
  if (world_) throw std::logic_error("Episode::Reset: called twice");
  SetUpWorld();
  current_ = Sweep(0);
  StartPlanner();
  Observe();
}

// The hint (the user's click: the centroid of the target's points in the first scan) and the
// recognizer.
void Episode::StartPlanner() {
  if (info_.target_points == 0) {
    throw std::runtime_error("target '" + scene_.target +
                             "' is hidden completely from the start view " +
                             ViewText(world_->view()) + ": no laser point hit it");
  }
  planner::RecognizerSetup setup;
  for (std::size_t i = 0; i < current_.hit_body_id.size(); ++i) {
    if (current_.hit_body_id[i] == target_body_) setup.hint_W += current_.scan.p_W[i];
  }
  setup.hint_W /= info_.target_points;
  first_target_points_ = info_.target_points;
  setup.rig = rig_;
  if (oracle_) setup.oracle_labels = &labels_;
  recognizer_ =
      planner::MakeRecognizer(database_, *preparations_, params_, std::move(policy_), setup);
  // A view the robot cannot drive to (it would hit an object on the way) is not chosen: the
  // policy picks again among the others (the step records the refused ones).
  recognizer_->SetMoveCheck([this](const planner::ViewPose& to) {
    const MoveResult check = world_->CheckMove(to);
    return check.ok ? std::string() : check.reason;
  });
}

// The planner perceives, updates and checks termination on the current scan; a final decision
// completes the step at once, otherwise a view is to be chosen.
void Episode::Observe() {
  sweep_s_ += info_.duration_s;
  view_ = world_->view();
  if (std::optional<planner::Decision> d = recognizer_->Observe(current_.scan, view_)) {
    CompleteStep(*d);
  }
}

bool Episode::Step(std::optional<planner::ViewPose> chosen, std::string reason) {
  if (!recognizer_) throw std::logic_error("Episode::Step: call Reset first");
  if (done_) throw std::logic_error("Episode::Step: the episode is over");
  const std::optional<planner::Decision> d =
      chosen ? recognizer_->SelectView(*chosen, std::move(reason)) : recognizer_->Select();
  if (!d) return false;
  CompleteStep(*d);
  if (!done_) {
    current_ = Sweep(static_cast<int>(recognizer_->records().size()));
    Observe();
  }
  return true;
}

std::vector<planner::ActionGain> Episode::candidates() const {
  return recognizer_ ? recognizer_->candidate_actions() : std::vector<planner::ActionGain>{};
}

bool Episode::gains_computed() const { return recognizer_ && recognizer_->gains_computed(); }

planner::ViewPose Episode::view() const { return world_ ? world_->view() : planner::ViewPose{}; }

// The step's decision is known: its record, files and log line; then the move, or the end.
void Episode::CompleteStep(const planner::Decision& decision) {
  decision_ = decision;
  const int k = static_cast<int>(recognizer_->records().size()) - 1;
  const planner::StepRecord& record = recognizer_->records().back();
  perception_s_ += record.timings.perception_s;
  decision_s_ += record.timings.update_s + record.timings.selection_s;
  step_timings_.push_back({{"index", k},
                           {"perception_s", record.timings.perception_s},
                           {"update_s", record.timings.update_s},
                           {"selection_s", record.timings.selection_s}});
  Json head = StepHead(k, view_, record, decision);
  // The truth probe, after the planner's update (never given to the planner).
  const planner::Observation* observed = recognizer_->last_observation();
  const ScanTruth scan_truth =
      MakeScanTruth(current_, *world_, target_body_, truth_.X_WO.translation());
  probes_.push_back(
      record.belief_updated && observed != nullptr
          ? ProbeTruth(truth_hypothesis_, *truth_class_, *observed, recognizer_->belief(),
                       params_.decision.belief, {}, &scan_truth)
          : ProbeTruthWithoutUpdate(truth_hypothesis_, *truth_class_, recognizer_->belief()));
  head["truth_probe"] = TruthProbeJson(probes_.back());
  WriteStepFiles(k);
  LogStep(k, view_, record, decision);
  if (decision.kind != planner::DecisionKind::kMoveTo) {
    steps_.push_back(head);
    done_ = true;
    return;
  }
  done_ = !Drive(view_, decision, head);
  steps_.push_back(head);
}

Json Episode::StepHead(int k, const planner::ViewPose& view, const planner::StepRecord& record,
                       const planner::Decision& decision) const {
  Json head{{"index", k},
            {"view", planner::ViewJson(view)},
            {"scan",
             {{"points", info_.points},
              {"target_points", info_.target_points},
              {"self_hits", info_.self_hits},
              {"sweep_s", info_.duration_s}}}};
  head.update(planner::StepRecordJson(record));
  head["decision"] = std::string(planner::ToString(decision.kind));
  return head;
}

void Episode::WriteStepFiles(int k) {
  if (options_.out_dir.empty()) return;
  if (options_.clouds) {
    WriteSweepPcd(options_.out_dir / ("step_" + std::to_string(k) + ".pcd"), current_);
  }
  if (!options_.snapshots) return;
  const auto tr = Clock::now();
  if (!renderer_) {
    renderer_ =
        std::make_unique<SnapshotRenderer>(options_.snapshot_width_px, options_.snapshot_height_px);
  }
  const WorldGeometry geometry = world_->Geometry();
  SnapshotOverlays overlays;
  overlays.points_W = current_.scan.p_W;
  for (int id : current_.hit_body_id) overlays.point_is_target.push_back(id == target_body_);
  overlays.sensor_origins_W.push_back(current_.scan.origin_W.front());
  if (const planner::Observation* observation = recognizer_->last_observation()) {
    overlays.obstacles = observation->primitives;
  }
  for (const planner::Hypothesis& h : recognizer_->belief()) {
    if (h.p <= 0.0) continue;
    overlays.hypotheses.push_back({h, catalog_->Find(h.class_name).mesh});
  }
  WritePng(options_.out_dir / ("step_" + std::to_string(k) + ".png"),
           renderer_->Render(geometry, OverviewCamera(geometry), overlays));
  render_s_ += Since(tr);
}

void Episode::LogStep(int k, const planner::ViewPose& view, const planner::StepRecord& record,
                      const planner::Decision& decision) const {
  if (log_ == nullptr) return;
  *log_ << "step " << k << "  view " << ViewText(view) << "  points " << info_.points << " (target "
        << info_.target_points << ")  hypotheses " << record.hypotheses.size() << "  f "
        << std::fixed << std::setprecision(3) << record.utility << "  → "
        << planner::ToString(decision.kind);
  if (decision.kind == planner::DecisionKind::kMoveTo) *log_ << " " << ViewText(decision.view);
  *log_ << "\n";
}

// Drives there: the cost of eq. 10 and the simulated duration. False when the sim refused.
bool Episode::Drive(const planner::ViewPose& from, const planner::Decision& decision, Json& head) {
  const planner::MoveCost cost = planner::CostOfMove(from, decision.view, params_.decision.cost);
  const MoveResult move = world_->MoveTo(decision.view);
  head["move"] = {
      {"to", planner::ViewJson(decision.view)},
      {"ok", move.ok},
      {"duration_s", move.duration_s},
      {"reason", move.reason},
      {"cost", {{"theta", cost.theta}, {"h", cost.h}, {"c0", cost.c0}, {"total", cost.total}}}};
  if (!move.ok) {
    outcome_ = Outcome::kGaveUp;
    reason_ = "the sim refused the move to " + ViewText(decision.view) + ": " + move.reason;
    reason_kind_ = ReasonKind::kMoveRefused;
    return false;
  }
  cost_theta_ += cost.theta;
  cost_h_ += cost.h;
  cost_0_ += cost.c0;
  motion_s_ += move.duration_s;
  return true;
}

// --- scoring -------------------------------------------------------------------------------

const EpisodeSummary& Episode::Result() {
  if (!done_) throw std::logic_error("Episode::Result: the episode is not over");
  if (!summary_) {
    Score();
    Recognize();
    Write();
  }
  return *summary_;
}

// The recognized metric: the planner's estimate at stop (the grasped pose, else its most
// probable hypothesis) against the truth, whatever the outcome.
void Episode::Recognize() {
  recognition_ = ScoreRecognition(*truth_class_, truth_.X_WO,
                                  EstimateAtStop(decision_, recognizer_->belief()));
}

void Episode::Score() {
  if (outcome_) return;  // the sim refused a move
  if (decision_.kind == planner::DecisionKind::kGiveUp) {
    outcome_ = decision_.reason == planner::GiveUpReason::kBudgetExhausted
                   ? Outcome::kBudgetExhausted
                   : Outcome::kGaveUp;
    reason_ = std::string(planner::ToString(decision_.reason)) + ": " + decision_.message;
    reason_kind_ = ReasonKind::kGaveUp;
    return;
  }
  const bool class_right = decision_.class_name == truth_.class_name;
  score_["class_right"] = class_right;
  if (!class_right) {
    outcome_ = Outcome::kWrongClass;
    reason_ = "chose " + decision_.class_name + ", the target is a " + truth_.class_name;
    reason_kind_ = ReasonKind::kWrongClass;
    return;
  }
  const double translation_m = (decision_.X_WO.translation() - truth_.X_WO.translation()).norm();
  const double rotation_rad =
      RotationErrorModuloSymmetry(*truth_class_, truth_.X_WO.linear(), decision_.X_WO.linear());
  const ScoringParams tolerances;
  score_["translation_error_m"] = translation_m;
  score_["rotation_error_rad"] = rotation_rad;
  const bool off_m = translation_m > tolerances.max_translation_error_m;
  const bool off_rad = rotation_rad > tolerances.max_yaw_error_rad;
  if (off_m || off_rad) {
    std::ostringstream s;
    s << std::fixed << std::setprecision(3) << "pose off by " << translation_m * 100.0 << " cm and "
      << rotation_rad * 180.0 / std::numbers::pi << "° modulo symmetry (tolerance 2 cm, 15°)";
    outcome_ = Outcome::kWrongPose;
    reason_ = s.str();
    reason_kind_ = off_m && off_rad ? ReasonKind::kPositionAndRotation
                   : off_m          ? ReasonKind::kPosition
                                    : ReasonKind::kRotation;
    return;
  }
  ScoreGrasp();
}

// The right class at the right pose: is the chosen grasp feasible in the world as it is?
void Episode::ScoreGrasp() {
  const auto grasp_it =
      std::find_if(truth_class_->grasps.begin(), truth_class_->grasps.end(),
                   [&](const planner::Grasp& g) { return g.name == decision_.grasp_name; });
  const double opening = grasp_it != truth_class_->grasps.end() ? grasp_it->opening_m : 0.09;
  const auto t_check = Clock::now();
  const std::vector<ObjectState> now = world_->Objects();
  const bool unmoved = std::equal(now.begin(), now.end(), objects_.begin(), objects_.end(),
                                  [](const ObjectState& a, const ObjectState& b) {
                                    return a.name == b.name && a.X_WO.matrix() == b.X_WO.matrix();
                                  });
  std::optional<GraspChecker> moved_checker;
  if (!unmoved) moved_checker.emplace(world_->Geometry(), pr2_);
  const GraspCheck check =
      (unmoved ? *start_checker_ : *moved_checker).Check(decision_.X_WG, opening, scene_.target);
  scoring_s_ += Since(t_check);
  score_["grasp"] = {{"name", decision_.grasp_name},
                     {"opening_m", opening},
                     {"feasible", check.feasible},
                     {"collisions", check.collisions},
                     {"left_finger_contact", check.left_finger_contact},
                     {"right_finger_contact", check.right_finger_contact}};
  outcome_ = check.feasible ? Outcome::kSuccess : Outcome::kInfeasibleGrasp;
  reason_ = check.reason;
  if (!check.feasible) {
    reason_kind_ =
        check.collisions.empty() ? ReasonKind::kNoFingerContact : ReasonKind::kGripperCollision;
  }
}

// --- writing -------------------------------------------------------------------------------

void Episode::Write() {
  const planner::DecisionParams& dp = params_.decision;
  const int observations = static_cast<int>(recognizer_->records().size());
  const double cost_total = cost_theta_ + cost_h_ + cost_0_;
  // The perception parameters as given (empty when no parameters were given: the defaults).
  const std::string perception_yaml =
      options_.params_file || options_.params ? planner::ToYaml(loaded_.perception) : std::string();
  Json& j = record_;
  std::vector<std::string> ablation_names;
  for (const planner::Ablation a : options_.ablations)
    ablation_names.emplace_back(planner::ToString(a));
  j["schema"] = kEpisodeSchema;
  j["inputs"] = {{"scene", options_.scene_name},
                 {"seed", scene_.seed},
                 {"objects", scene_.objects.size()},
                 {"target", scene_.target},
                 {"policy", policy_name_},
                 {"ablations", ablation_names},
                 {"max_observations", dp.max_observations},
                 {"laser_preset", laser_.preset},
                 {"utility_threshold", dp.utility_threshold},
                 {"cost",
                  {{"c_theta_per_rad", dp.cost.c_theta_per_rad},
                   {"c_h_per_m", dp.cost.c_h_per_m},
                   {"c_0", dp.cost.c_0}}},
                 {"perception_params", perception_yaml},
                 {"decision_params", planner::ToYaml(dp)},
                 {"versions", {{"vantage", VANTAGE_VERSION_STRING}, {"bullet", BulletVersion()}}}};
  j["truth"] = {
      {"target", truth_.name},
      {"class", truth_.class_name},
      {"X_WO", planner::PoseJson(truth_.X_WO)},
      {"first_scan_target_points", first_target_points_},
      {"visible_fraction", visible_fraction_},
      {"oracle_graspable", !oracle_grasp_.empty()},
      {"oracle_grasp", oracle_grasp_.empty() ? Json(nullptr) : Json(oracle_grasp_.front())},
      {"objects", Json::array()}};
  for (const ObjectState& o : objects_) {
    j["truth"]["objects"].push_back(
        Json{{"name", o.name}, {"class", o.class_name}, {"X_WO", planner::PoseJson(o.X_WO)}});
  }
  j["truth_probe"] = TruthProbeSummaryJson(probes_);
  j["steps"] = steps_;
  j["decision"] = planner::DecisionJson(decision_);
  j["result"] = {{"outcome", std::string(ToString(*outcome_))},
                 {"reason", reason_},
                 {"reason_kind", ToString(reason_kind_, decision_.reason)},
                 {"score", score_},
                 {"recognized", recognition_.recognized},
                 {"success", recognition_.recognized && *outcome_ == Outcome::kSuccess},
                 {"recognition", RecognitionJson(recognition_)}};
  j["scene_generation"] =
      options_.scene_generation ? SceneGenerationJson(*options_.scene_generation) : Json(nullptr);
  j["totals"] = {
      {"observations", observations},
      {"cost", {{"total", cost_total}, {"theta", cost_theta_}, {"h", cost_h_}, {"c0", cost_0_}}},
      {"robot_time_s", motion_s_ + sweep_s_},
      {"motion_s", motion_s_},
      {"sweep_s", sweep_s_}};
  j["timings"] = {
      {"settle_s", settle_s_},      {"scan_s", scan_s_},           {"perception_s", perception_s_},
      {"decision_s", decision_s_},  {"render_s", render_s_},       {"scoring_s", scoring_s_},
      {"total_s", Since(t_start_)}, {"threads", options_.threads}, {"steps", step_timings_}};

  EpisodeSummary summary;
  summary.outcome = *outcome_;
  summary.reason = reason_;
  summary.observations = observations;
  summary.cost = cost_total;
  summary.robot_time_s = motion_s_ + sweep_s_;
  if (!options_.out_dir.empty()) {
    summary.episode_json = options_.out_dir / "episode.json";
    common::WriteFileAtomically(summary.episode_json, j.dump(2) + "\n");
  }
  if (log_ != nullptr) {
    *log_ << "result " << ToString(*outcome_) << (reason_.empty() ? "" : " (" + reason_ + ")")
          << "  observations " << observations << "  cost " << std::fixed << std::setprecision(3)
          << cost_total << "  robot time " << std::setprecision(1) << summary.robot_time_s
          << " s  wall " << Since(t_start_) << " s\n";
  }
  summary_ = std::move(summary);
}

EpisodeSummary RunEpisode(const Scene& scene, const EpisodeOptions& options,
                          const planner::ObjectDatabase& database, const Pr2Model& pr2,
                          std::ostream* log) {
  Episode episode(scene, options, database, pr2, log);
  episode.Reset();
  while (!episode.Done()) episode.Step();
  return episode.Result();
}

}  // namespace vantage::sim
