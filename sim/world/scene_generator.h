#pragma once
/// @file
/// Randomized clutter scenes from a seed: object count, class mix, table, and a target whose
/// visible fraction from the start view lies in a requested band, measured with the laser
/// against ground truth. Every scene is a function of its spec alone.

#include <cstdint>
#include <functional>
#include <optional>
#include <string>
#include <vector>

#include "planner/decision/params.h"
#include "sim/laser/laser.h"
#include "sim/robot/pr2.h"
#include "sim/world/object_catalog.h"
#include "sim/world/scene.h"
#include "sim/world/world.h"

namespace vantage::sim {

struct RandomSceneSpec {
  std::uint64_t seed = 0;
  /// Objects dropped on the table (≥ 1 without a base scene; ≥ 0 with one), each of a class
  /// drawn uniformly from `classes`, named <class>_<index in the scene>.
  int objects = 5;
  std::vector<std::string> classes;  ///< classes to draw from, uniformly; empty: the catalog's
  TableSpec table;                   ///< default: round, 0.5 m radius, top at 0.75 m
  planner::ViewPose start_view{0.0, 0.1};
  /// A scene to start from: its table, robot, drop settings, objects (posed or dropped) and
  /// target are kept (`table` and `start_view` above are then ignored), and the `objects`
  /// drawn here are appended to its objects.
  std::optional<Scene> base;
  /// How the target is chosen when the base scene names none.
  enum class TargetChoice {
    kVisible,  ///< the first object, in a seeded order, whose visible fraction is in `visible`
    kAny,      ///< a seeded uniform pick, without looking
  };
  TargetChoice target_choice = TargetChoice::kVisible;
  /// Visible fraction band of the target from the start view (lo..hi); none: any target with at
  /// least one visible point.
  std::optional<std::pair<double, double>> visible;
  /// Scenes drawn (seed, then derived seeds) before giving up. Each draw costs one drop and
  /// settle plus, per start view tried, one noise-free sweep of the clutter and one of each
  /// candidate target alone: with 10 objects well under a second of CPU per start view.
  int max_draws = 12;
  /// Start views tried per settled draw: the spec's start view first, then the other
  /// start_angles − 1 base angles start + k·2π/start_angles (k = 1..start_angles − 1, torso as
  /// in the start view) in an order seeded by the draw. A start view is kept only when the
  /// robot touches nothing there nor at any view of `ring`, and the target choice below
  /// succeeds from it; the scene then records it as its start view. 1: the start view only.
  int start_angles = 8;
  /// The views a planner may visit from a start view (planner::MakeActionGrid of these
  /// parameters about it): a start view with any of them touching the table or an object (a
  /// pan overhanging the edge) is refused. None: only the start view itself is checked.
  std::optional<planner::ActionGridParams> ring = planner::ActionGridParams{};
  /// A further condition on the target, asked of each candidate that passed the band (in the
  /// same seeded order; with kAny, of each object in that order): "" accepts it, anything else
  /// says why not. None: every candidate is accepted. The episode layer offers one that asks
  /// for a grasp an oracle could take (sim::GraspableTargetCondition, `--graspable`).
  std::function<std::string(const World& world, const std::string& target)> target_condition;
};

/// Why draws were rejected, for the generator's statistics.
/// Why draws and start views were rejected, for the generator's statistics. A settled draw is
/// rejected when every start view tried was; it counts once, under the reason of its last view.
struct SceneRejections {
  int did_not_settle = 0;      ///< World::Build threw SettleError (time-out, objects off table)
  int target_out_of_band = 0;  ///< every object tried as the target fell outside the band
  int target_refused = 0;      ///< some were in the band, but target_condition refused them all
  int start_view_blocked = 0;  ///< the robot touched an object at every start view tried
  int draws = 0;               ///< scenes drawn in all (accepted one included)
  /// Start views tried over all settled draws (accepted one included); of them, refused
  /// because the robot touched something at the start view, or at a view of the ring.
  int views = 0;
  int start_view_collisions = 0;
  int ring_collisions = 0;
  std::string last_error;  ///< the message of the last rejected draw
};

struct GeneratedScene {
  Scene scene;  ///< settled: every object with its resting pose
  /// Of the target from the start view (0 when there is no target, or with kAny).
  double visible_fraction = 0.0;
  int target_points = 0;        ///< laser points on the target from the start view
  int target_points_alone = 0;  ///< the same sweep with every other object removed
  SceneRejections rejections;
  SettleReport settle;  ///< what the accepted draw's drop and settle did
};

/// The fraction of the target's laser points that the other objects leave visible from the
/// world's current view: hits on the target in the full world over hits with the target alone.
/// Returns (hits, hits alone).
std::pair<int, int> TargetVisibility(const World& world, const std::string& target,
                                     const LaserParams& laser, int threads);

/// The narrowest visible band a request may ask for (CheckVisibleBand).
inline constexpr double kMinBandWidth = 0.05;

/// Whether a visible-fraction band can be met at all by a scene of `objects` objects; "" when it
/// can, else why not. A band must lie within [0, 1] and contain a fraction above 0 (the target
/// needs one visible point); with a single object nothing can hide it, so the band must
/// contain 1. It must also be at least kMinBandWidth wide unless it is the point 1 (fully
/// visible targets are common; a fraction in a narrower band is left to chance). A campaign
/// checks each object count it will draw before it starts.
std::string CheckVisibleBand(std::pair<double, double> band, int objects);

/// Draws objects and classes with a generator seeded from the spec's seed, drops and settles
/// them (World::Build, seeded by the draw's seed), then tries start views (see start_angles
/// and ring) and from each picks the target: objects are tried in a seeded order and the first
/// whose visible fraction lies in the band (and that target_condition accepts) wins (or, kAny,
/// a seeded pick; or the base scene's target). A draw with no start view and target accepted,
/// or that does not settle (SettleError), is redrawn from a seed derived from (seed, draw); the
/// scene records the seed of the draw and the start view that were kept. The first draw's first
/// start view is what the generator did before it tried other views: a scene accepted there is
/// unchanged.
/// @throws std::runtime_error naming the seed, the rejection counts and the last rejection's
///         message when max_draws draws fail; at once for unknown classes, a drop region too
///         small for the objects, a band no target can reach (CheckVisibleBand) and other bad
///         input.
GeneratedScene GenerateScene(const RandomSceneSpec& spec, const ObjectCatalog& catalog,
                             const Pr2Model& pr2, const LaserParams& laser, int threads,
                             const WorldOptions& options = {});

}  // namespace vantage::sim
