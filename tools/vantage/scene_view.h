#pragma once
// Shared by `vantage scan` and `vantage render`: parse "A,B" pairs and build a scene's settled
// world with the robot at a requested view (by calling the world's own loaders).

#include <memory>
#include <string>
#include <utility>

#include "sim/core/world_geometry.h"
#include "sim/robot/pr2.h"
#include "sim/world/scene.h"
#include "sim/world/world.h"

namespace vantage::tools {

/// "0.5,0.1" → (0.5, 0.1). @throws std::invalid_argument naming `option`.
std::pair<double, double> ParsePair(const std::string& text, const std::string& option,
                                    char separator = ',');

/// A world built from a scene file, and what it was built from (the world points at `pr2`).
struct SceneWorld {
  sim::Scene scene;
  std::unique_ptr<sim::Pr2Model> pr2;
  std::unique_ptr<sim::World> world;
};

/// Loads the scene, the object database (`db_dir`, or the default) and the PR2 model, sets the
/// start view to `view` ("THETA,H"; empty keeps the scene's) and builds the settled world.
/// @throws std::runtime_error / std::invalid_argument naming the file or option at fault (a view
/// outside the torso range, a view where the robot would collide, ...).
SceneWorld BuildSceneWorld(const std::string& scene_file, const std::string& view,
                           const std::string& db_dir);

/// The body id of the object named `name`, or -1 when there is none.
int TargetBodyId(const sim::WorldGeometry& geometry, const std::string& name);

}  // namespace vantage::tools
