#include "sim/world/scene_generator.h"

#include <algorithm>
#include <cmath>
#include <map>
#include <numbers>
#include <optional>
#include <random>
#include <sstream>
#include <stdexcept>

#include "common/random.h"
#include "planner/core/pose.h"
#include "planner/decision/actions.h"
#include "sim/laser/ray_scene.h"

namespace vantage::sim {
namespace {

// An index in [0, n) from 53 random bits: the same on every platform, unlike the standard
// distributions.
std::size_t Pick(std::mt19937_64& rng, std::size_t n) {
  return static_cast<std::size_t>(static_cast<double>(rng() >> 11) * 0x1.0p-53 *
                                  static_cast<double>(n));
}

int CountHits(const WorldGeometry& geometry, int body_id, const LaserParams& laser,
              const std::vector<Eigen::Isometry3d>& X_WL, int threads) {
  LaserParams exact = laser;
  exact.noise_sigma_m = 0.0;
  const SweepResult sweep = Sweep(RayScene(geometry), geometry, exact, X_WL, 0, threads);
  return static_cast<int>(std::count(sweep.hit_body_id.begin(), sweep.hit_body_id.end(), body_id));
}

int BodyIdOf(const World& world, const std::string& name) {
  for (const BodyGeometry& body : world.Geometry().bodies) {
    if (body.kind == BodyKind::kObject && body.name == name) return body.body_id;
  }
  throw std::runtime_error("no object named '" + name + "' in the world");
}

std::vector<Eigen::Isometry3d> LaserPoses(const World& world, const LaserParams& laser) {
  std::vector<Eigen::Isometry3d> X_WL;
  for (double tilt : TiltAngles(laser)) X_WL.push_back(world.LaserPose(world.view(), tilt));
  return X_WL;
}

// Hits per body id of one noise-free sweep of the whole world from its current view.
std::map<int, int> HitsByBody(const World& world, const LaserParams& laser, int threads) {
  const WorldGeometry geometry = world.Geometry();
  LaserParams exact = laser;
  exact.noise_sigma_m = 0.0;
  const SweepResult sweep =
      Sweep(RayScene(geometry), geometry, exact, LaserPoses(world, laser), 0, threads);
  std::map<int, int> hits;
  for (int id : sweep.hit_body_id) ++hits[id];
  return hits;
}

// Hits on `target` from the current view with every other object removed.
int HitsAlone(const World& world, const std::string& target, const LaserParams& laser,
              int threads) {
  const WorldGeometry geometry = world.Geometry();
  int target_id = -1;
  WorldGeometry alone;
  for (const BodyGeometry& body : geometry.bodies) {
    if (body.kind == BodyKind::kObject && body.name == target) target_id = body.body_id;
    if (body.kind != BodyKind::kObject || body.name == target) alone.bodies.push_back(body);
  }
  if (target_id < 0) throw std::runtime_error("no object named '" + target + "' in the world");
  return CountHits(alone, target_id, laser, LaserPoses(world, laser), threads);
}

}  // namespace

std::pair<int, int> TargetVisibility(const World& world, const std::string& target,
                                     const LaserParams& laser, int threads) {
  const int target_id = BodyIdOf(world, target);
  const std::map<int, int> hits = HitsByBody(world, laser, threads);
  const auto it = hits.find(target_id);
  return {it == hits.end() ? 0 : it->second, HitsAlone(world, target, laser, threads)};
}

std::string CheckVisibleBand(std::pair<double, double> band, int objects) {
  const auto [lo, hi] = band;
  std::ostringstream why;
  if (!(std::isfinite(lo) && std::isfinite(hi)) || lo < 0.0 || hi > 1.0 || lo > hi) {
    why << "the band " << lo << ".." << hi << " must lie within 0..1 with A ≤ B";
  } else if (hi <= 0.0) {
    why << "no target can be " << hi << " visible: it needs at least one visible point";
  } else if (objects < 2 && hi < 1.0) {
    why << "with " << objects
        << " object nothing can hide the target: it is fully visible, outside " << lo << ".." << hi;
  } else if (hi - lo < kMinBandWidth && lo < 1.0) {
    why << "the band " << lo << ".." << hi << " is narrower than " << kMinBandWidth
        << " (only 1..1, the fully visible target, may be a point)";
  }
  return why.str();
}

namespace {

// The classes to draw from. @throws std::runtime_error for a spec no draw can satisfy: no
// objects, too many, unknown classes, a visible band no target can meet.
std::vector<std::string> CheckedClasses(const RandomSceneSpec& spec, const ObjectCatalog& catalog) {
  if (spec.objects < (spec.base ? 0 : 1)) {
    throw std::runtime_error("a random scene needs at least one object");
  }
  if (spec.start_angles < 1) throw std::runtime_error("start_angles must be at least 1");
  const std::size_t base_objects = spec.base ? spec.base->objects.size() : 0;
  if (spec.objects > kMaxSceneObjects ||
      base_objects + static_cast<std::size_t>(spec.objects) > kMaxSceneObjects) {
    throw std::runtime_error("a random scene of " + std::to_string(base_objects + spec.objects) +
                             " objects: at most " + std::to_string(kMaxSceneObjects) +
                             " fit a scene");
  }
  const std::vector<std::string> classes = spec.classes.empty() ? catalog.names() : spec.classes;
  for (const std::string& name : classes) catalog.Find(name);  // throws for unknown classes
  if (classes.empty() && spec.objects > 0) {
    throw std::runtime_error("no object classes to draw from");
  }
  if (spec.base) {
    for (const SceneObject& object : spec.base->objects) catalog.Find(object.class_name);
  }
  if (spec.visible && spec.target_choice == RandomSceneSpec::TargetChoice::kVisible &&
      !(spec.base && !spec.base->target.empty())) {
    const int objects =
        spec.objects + (spec.base ? static_cast<int>(spec.base->objects.size()) : 0);
    if (const std::string why = CheckVisibleBand(*spec.visible, objects); !why.empty()) {
      throw std::runtime_error("visible band: " + why);
    }
  }
  return classes;
}

// One draw's scene before settling: the base (or the spec's table and view) and the objects
// drawn from `classes`.
Scene DrawScene(const RandomSceneSpec& spec, const std::vector<std::string>& classes,
                std::uint64_t seed, std::mt19937_64& rng) {
  Scene scene;
  if (spec.base) {
    scene = *spec.base;
  } else {
    scene.table = spec.table;
    scene.start_view = spec.start_view;
  }
  scene.seed = seed;
  for (int i = 0; i < spec.objects; ++i) {
    SceneObject object;
    object.class_name = classes[Pick(rng, classes.size())];
    object.name = object.class_name + "_" + std::to_string(scene.objects.size());
    scene.objects.push_back(object);
  }
  return scene;
}

// 0 .. n-1 in a seeded order.
std::vector<std::size_t> SeededOrder(std::mt19937_64& rng, std::size_t n) {
  std::vector<std::size_t> order(n);
  for (std::size_t i = 0; i < order.size(); ++i) order[i] = i;
  for (std::size_t i = order.size(); i > 1; --i) std::swap(order[i - 1], order[Pick(rng, i)]);
  return order;
}

// Start views: the scene's own first, then the others around the table in a seeded order.
std::vector<planner::ViewPose> StartViews(const RandomSceneSpec& spec,
                                          const planner::ViewPose& start, std::uint64_t seed) {
  std::vector<planner::ViewPose> views{start};
  std::vector<planner::ViewPose> others;
  for (int k = 1; k < spec.start_angles; ++k) {
    others.push_back(
        {planner::WrapAngle(start.base_angle_rad + 2.0 * std::numbers::pi * k / spec.start_angles),
         start.torso_m});
  }
  std::mt19937_64 view_rng(common::SplitMix64(seed ^ 0x57A127ULL));
  for (std::size_t i = others.size(); i > 1; --i) {
    std::swap(others[i - 1], others[Pick(view_rng, i)]);
  }
  views.insert(views.end(), others.begin(), others.end());
  return views;
}

// Places the robot at `view`. Why it cannot start there (it touches an object, there or at a
// view of its ring), or "" when it can.
std::string StartViewBlocked(World& world, const RandomSceneSpec& spec,
                             const planner::ViewPose& view, SceneRejections& rejections) {
  if (const std::vector<std::string> hit = world.PlaceRobotAt(view); !hit.empty()) {
    ++rejections.start_view_collisions;
    return "the robot touches " + hit.front();
  }
  if (!spec.ring) return "";
  for (const planner::ViewPose& v : planner::MakeActionGrid(*spec.ring, view)) {
    if (const std::vector<std::string> hit = world.RobotCollisions(v); !hit.empty()) {
      std::ostringstream at;
      at << "the robot at the ring view (θ " << v.base_angle_rad << ", h " << v.torso_m
         << ") touches " << hit.front();
      ++rejections.ring_collisions;
      return at.str();
    }
  }
  return "";
}

// The target condition's answers for one draw's world (they do not depend on the view).
class TargetRefusals {
 public:
  TargetRefusals(const RandomSceneSpec& spec, const World& world) : spec_(spec), world_(world) {}

  // Whether the condition refuses `name` (asked once per name); a refusal becomes last().
  bool Refused(const std::string& name) {
    if (!spec_.target_condition) return false;
    auto it = answers_.find(name);
    if (it == answers_.end())
      it = answers_.emplace(name, spec_.target_condition(world_, name)).first;
    if (!it->second.empty()) last_ = it->second;
    return !it->second.empty();
  }
  // The condition's last refusal at this view.
  const std::string& last() const { return last_; }
  void ClearLast() { last_.clear(); }
  // Whether it was asked about all `objects` and refused every one.
  bool RefusedAll(std::size_t objects) const {
    return answers_.size() == objects &&
           std::all_of(answers_.begin(), answers_.end(),
                       [](const auto& answer) { return !answer.second.empty(); });
  }

 private:
  const RandomSceneSpec& spec_;
  const World& world_;
  std::map<std::string, std::string> answers_;
  std::string last_;
};

// The target chosen from the current view, with its hits in the world and alone.
struct TargetPick {
  std::string name;
  int hits = 0;
  int alone = 0;
};

// The scene's own target, else the first object in `order` the spec accepts (any, or in the
// visible band) and the condition does not refuse; nothing when none is.
std::optional<TargetPick> PickTarget(const World& world, const Scene& scene,
                                     const RandomSceneSpec& spec,
                                     const std::vector<std::size_t>& order,
                                     const LaserParams& laser, int threads,
                                     TargetRefusals& refusals) {
  if (scene.objects.empty()) return TargetPick{};
  if (!scene.target.empty()) {
    const auto [hits, alone] = TargetVisibility(world, scene.target, laser, threads);
    return TargetPick{scene.target, hits, alone};
  }
  refusals.ClearLast();
  if (spec.target_choice == RandomSceneSpec::TargetChoice::kAny) {
    for (std::size_t index : order) {
      if (!refusals.Refused(scene.objects[index].name)) {
        return TargetPick{scene.objects[index].name, 0, 0};
      }
    }
    return std::nullopt;
  }
  const std::map<int, int> hits_by_body = HitsByBody(world, laser, threads);
  for (std::size_t index : order) {
    const std::string& name = scene.objects[index].name;
    const auto it = hits_by_body.find(BodyIdOf(world, name));
    const int hits = it == hits_by_body.end() ? 0 : it->second;
    if (hits == 0) continue;
    const int alone = HitsAlone(world, name, laser, threads);
    if (alone == 0) continue;
    const double fraction = static_cast<double>(hits) / alone;
    if (spec.visible && (fraction < spec.visible->first || fraction > spec.visible->second)) {
      continue;
    }
    if (refusals.Refused(name)) continue;
    return TargetPick{name, hits, alone};
  }
  return std::nullopt;
}

// One draw: the scene drawn, built and settled, then each start view in turn until one has an
// accepted target. Nothing when the draw is rejected (counted in `rejections`, with the message
// of the view that got furthest: blocked < out of band < refused by the condition).
std::optional<GeneratedScene> TryDraw(const RandomSceneSpec& spec, const ObjectCatalog& catalog,
                                      const std::vector<std::string>& classes, const Pr2Model& pr2,
                                      const LaserParams& laser, int threads,
                                      const WorldOptions& options, int draw,
                                      SceneRejections& rejections) {
  ++rejections.draws;
  const std::uint64_t seed =
      draw == 0 ? spec.seed : common::SplitMix64(spec.seed * 1000003ULL + draw);
  std::mt19937_64 rng(common::SplitMix64(seed ^ 0x5CE11E5ULL));
  const Scene scene = DrawScene(spec, classes, seed, rng);
  std::optional<World> world;
  try {
    world.emplace(World::Build(scene, catalog, pr2, options));
  } catch (const SettleError& e) {
    ++rejections.did_not_settle;
    rejections.last_error = e.what();
    return std::nullopt;
  }
  // The objects in a seeded order (drawn before the start views' order: the first view's
  // choice is the same as when only one view was tried).
  const std::vector<std::size_t> order = SeededOrder(rng, scene.objects.size());
  const SettleReport settle = world->build_report();
  TargetRefusals refusals(spec, *world);
  enum class Why { kNone, kBlocked, kBand, kRefused } why = Why::kNone;
  std::string why_message;
  std::ostringstream message;
  auto reject_view = [&](Why view_why) {
    if (view_why > why) {
      why = view_why;
      why_message = message.str();
    }
  };
  for (const planner::ViewPose& view : StartViews(spec, scene.start_view, seed)) {
    ++rejections.views;
    message.str("");
    message << "no start view of draw " << draw << " (seed " << seed << ") was accepted; at "
            << "base angle " << view.base_angle_rad << " rad ";
    if (const std::string blocked = StartViewBlocked(*world, spec, view, rejections);
        !blocked.empty()) {
      message << blocked;
      reject_view(Why::kBlocked);
      continue;
    }
    if (const std::optional<TargetPick> pick =
            PickTarget(*world, scene, spec, order, laser, threads, refusals)) {
      GeneratedScene generated;
      generated.scene = world->SettledScene();
      generated.settle = settle;
      generated.scene.target = pick->name;
      generated.target_points = pick->hits;
      generated.target_points_alone = pick->alone;
      generated.visible_fraction =
          pick->alone > 0 ? static_cast<double>(pick->hits) / pick->alone : 0.0;
      generated.rejections = rejections;
      return generated;
    }
    if (!refusals.last().empty()) {
      message << "no object was accepted as the target; last refusal: " << refusals.last();
      reject_view(Why::kRefused);
      // The condition does not depend on the view: when it refused every object, no other
      // start view can do better.
      if (refusals.RefusedAll(scene.objects.size())) break;
      continue;
    }
    if (spec.visible) {
      message << "no object had a visible fraction in [" << spec.visible->first << ", "
              << spec.visible->second << "]";
    } else {
      message << "no object was visible";
    }
    reject_view(Why::kBand);
  }
  switch (why) {
    case Why::kBlocked:
      ++rejections.start_view_blocked;
      break;
    case Why::kRefused:
      ++rejections.target_refused;
      break;
    default:
      ++rejections.target_out_of_band;
  }
  rejections.last_error = why_message;
  return std::nullopt;
}

}  // namespace

GeneratedScene GenerateScene(const RandomSceneSpec& spec, const ObjectCatalog& catalog,
                             const Pr2Model& pr2, const LaserParams& laser, int threads,
                             const WorldOptions& options) {
  const std::vector<std::string> classes = CheckedClasses(spec, catalog);
  SceneRejections rejections;
  for (int draw = 0; draw < spec.max_draws; ++draw) {
    if (std::optional<GeneratedScene> generated =
            TryDraw(spec, catalog, classes, pr2, laser, threads, options, draw, rejections)) {
      return std::move(*generated);
    }
  }
  std::ostringstream message;
  message << "seed " << spec.seed << ": no scene in " << rejections.draws << " draws was accepted ("
          << rejections.did_not_settle << " did not settle, " << rejections.start_view_blocked
          << " had the robot touch an object at every start view tried, "
          << rejections.target_out_of_band << " had no object in the visible band, "
          << rejections.target_refused << " had no object the target condition accepted; "
          << rejections.views << " start views tried: " << rejections.start_view_collisions
          << " with the robot touching an object, " << rejections.ring_collisions
          << " with a view of its ring touching one); last: " << rejections.last_error;
  throw std::runtime_error(message.str());
}

}  // namespace vantage::sim
