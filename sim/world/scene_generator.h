#pragma once
/// @file
/// Randomized clutter scenes from a seed: object count, class mix, table, and a target whose
/// visible fraction from the start view lies in a requested band, measured with the laser
/// against ground truth. Every scene is a function of its spec alone.

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "sim/laser/laser.h"
#include "sim/robot/pr2.h"
#include "sim/world/object_catalog.h"
#include "sim/world/scene.h"
#include "sim/world/world.h"

namespace vantage::sim {

struct RandomSceneSpec {
  std::uint64_t seed = 0;
  int objects = 5;                   ///< objects dropped on the table (≥ 1)
  std::vector<std::string> classes;  ///< classes to draw from, uniformly; empty: the catalog's
  TableSpec table;                   ///< default: round, 0.5 m radius, top at 0.75 m
  planner::ViewPose start_view{0.0, 0.1};
  /// Visible fraction band of the target from the start view (lo..hi); none: any target with at
  /// least one visible point.
  std::optional<std::pair<double, double>> visible;
  int max_draws = 12;  ///< scenes drawn (seed, then derived seeds) before giving up
};

/// Why draws were rejected, for the generator's statistics.
struct SceneRejections {
  int did_not_settle = 0;
  int target_out_of_band = 0;  ///< every object tried as the target fell outside the band
  int draws = 0;               ///< scenes drawn in all (accepted one included)
};

struct GeneratedScene {
  Scene scene;                    ///< settled: every object with its resting pose
  double visible_fraction = 0.0;  ///< of the target from the start view
  int target_points = 0;          ///< laser points on the target from the start view
  int target_points_alone = 0;    ///< the same sweep with every other object removed
  SceneRejections rejections;
};

/// The fraction of the target's laser points that the other objects leave visible from the
/// world's current view: hits on the target in the full world over hits with the target alone.
/// Returns (hits, hits alone).
std::pair<int, int> TargetVisibility(const World& world, const std::string& target,
                                     const LaserParams& laser, int threads);

/// Draws objects and classes with a generator seeded from the spec's seed, drops and settles
/// them, then picks the target: objects are tried in a seeded order and the first whose visible
/// fraction lies in the band wins. A draw with no such object, or that does not settle, is
/// redrawn from a seed derived from (seed, draw).
/// @throws std::runtime_error naming the seed and the rejection counts when max_draws draws fail,
///         or for unknown classes.
GeneratedScene GenerateScene(const RandomSceneSpec& spec, const ObjectCatalog& catalog,
                             const Pr2Model& pr2, const LaserParams& laser, int threads,
                             const WorldOptions& options = {});

}  // namespace vantage::sim
