#include "sim/world/scene_generator.h"

#include <algorithm>
#include <random>
#include <sstream>
#include <stdexcept>

#include "common/random.h"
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

}  // namespace

std::pair<int, int> TargetVisibility(const World& world, const std::string& target,
                                     const LaserParams& laser, int threads) {
  const WorldGeometry geometry = world.Geometry();
  int target_id = -1;
  WorldGeometry alone;
  for (const BodyGeometry& body : geometry.bodies) {
    if (body.kind == BodyKind::kObject && body.name == target) target_id = body.body_id;
    if (body.kind != BodyKind::kObject || body.name == target) alone.bodies.push_back(body);
  }
  if (target_id < 0) throw std::runtime_error("no object named '" + target + "' in the world");
  std::vector<Eigen::Isometry3d> X_WL;
  for (double tilt : TiltAngles(laser)) X_WL.push_back(world.LaserPose(world.view(), tilt));
  return {CountHits(geometry, target_id, laser, X_WL, threads),
          CountHits(alone, target_id, laser, X_WL, threads)};
}

GeneratedScene GenerateScene(const RandomSceneSpec& spec, const ObjectCatalog& catalog,
                             const Pr2Model& pr2, const LaserParams& laser, int threads,
                             const WorldOptions& options) {
  if (spec.objects < (spec.base ? 0 : 1)) {
    throw std::runtime_error("a random scene needs at least one object");
  }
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
  SceneRejections rejections;
  for (int draw = 0; draw < spec.max_draws; ++draw) {
    ++rejections.draws;
    const std::uint64_t seed =
        draw == 0 ? spec.seed : common::SplitMix64(spec.seed * 1000003ULL + draw);
    std::mt19937_64 rng(common::SplitMix64(seed ^ 0x5CE11E5ULL));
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
    std::optional<World> world;
    try {
      world.emplace(World::Build(scene, catalog, pr2, options));
    } catch (const SettleError& e) {
      ++rejections.did_not_settle;
      rejections.last_error = e.what();
      continue;
    }
    GeneratedScene generated;
    generated.scene = world->SettledScene();
    generated.settle = world->build_report();
    auto accept = [&](const std::string& target, int hits, int alone) {
      generated.scene.target = target;
      generated.target_points = hits;
      generated.target_points_alone = alone;
      generated.visible_fraction = alone > 0 ? static_cast<double>(hits) / alone : 0.0;
      generated.rejections = rejections;
      return generated;
    };
    if (scene.objects.empty()) return accept("", 0, 0);
    if (!scene.target.empty()) {
      const auto [hits, alone] = TargetVisibility(*world, scene.target, laser, threads);
      return accept(scene.target, hits, alone);
    }
    // Try the objects as the target in a seeded order.
    std::vector<std::size_t> order(scene.objects.size());
    for (std::size_t i = 0; i < order.size(); ++i) order[i] = i;
    for (std::size_t i = order.size(); i > 1; --i) std::swap(order[i - 1], order[Pick(rng, i)]);
    std::string refusal;  // the condition's last answer
    auto refused = [&](const std::string& name) {
      if (!spec.target_condition) return false;
      refusal = spec.target_condition(*world, name);
      return !refusal.empty();
    };
    if (spec.target_choice == RandomSceneSpec::TargetChoice::kAny) {
      for (std::size_t index : order) {
        if (!refused(scene.objects[index].name)) return accept(scene.objects[index].name, 0, 0);
      }
    } else {
      for (std::size_t index : order) {
        const std::string& name = scene.objects[index].name;
        const auto [hits, alone] = TargetVisibility(*world, name, laser, threads);
        if (hits == 0 || alone == 0) continue;
        const double fraction = static_cast<double>(hits) / alone;
        if (spec.visible && (fraction < spec.visible->first || fraction > spec.visible->second)) {
          continue;
        }
        if (refused(name)) continue;
        return accept(name, hits, alone);
      }
    }
    std::ostringstream message;
    message << "no object of draw " << draw << " (seed " << seed << ") ";
    if (!refusal.empty()) {
      ++rejections.target_refused;
      message << "was accepted as the target; last refusal: " << refusal;
      rejections.last_error = message.str();
      continue;
    }
    ++rejections.target_out_of_band;
    if (spec.visible) {
      message << "had a visible fraction in [" << spec.visible->first << ", "
              << spec.visible->second << "]";
    } else {
      message << "was visible from the start view";
    }
    rejections.last_error = message.str();
  }
  std::ostringstream message;
  message << "seed " << spec.seed << ": no scene in " << rejections.draws << " draws was accepted ("
          << rejections.did_not_settle << " did not settle, " << rejections.target_out_of_band
          << " had no object in the visible band, " << rejections.target_refused
          << " had no object the target condition accepted); last: " << rejections.last_error;
  throw std::runtime_error(message.str());
}

}  // namespace vantage::sim
