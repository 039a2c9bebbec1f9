#include "tools/vantage/scene_view.h"

#include <cmath>
#include <sstream>
#include <stdexcept>

#include "planner/objects/object_database.h"
#include "sim/world/object_catalog.h"

namespace vantage::tools {

std::pair<double, double> ParsePair(const std::string& text, const std::string& option,
                                    char separator) {
  std::istringstream in(text);
  double a = 0.0, b = 0.0;
  char sep = 0;
  if (!(in >> a >> sep >> b) || sep != separator || !(in >> std::ws).eof()) {
    throw std::invalid_argument(option + ": expected two numbers A" + std::string(1, separator) +
                                "B, got '" + text + "'");
  }
  return {a, b};
}

SceneWorld BuildSceneWorld(const std::string& scene_file, const std::string& view,
                           const std::string& db_dir) {
  SceneWorld out;
  out.scene = sim::LoadScene(scene_file);
  out.pr2 = std::make_unique<sim::Pr2Model>(sim::Pr2Model::LoadDefault());
  if (!view.empty()) {
    const auto [theta, h] = ParsePair(view, "--view");
    if (!(std::abs(theta) <= 100.0)) {  // as a scene file's base_angle_rad
      throw std::invalid_argument("--view: base angle " + view + " is outside [-100, 100] rad");
    }
    if (!(h >= out.pr2->torso_min_m() && h <= out.pr2->torso_max_m())) {
      std::ostringstream message;
      message << "--view: torso height " << h << " m is outside the torso range ["
              << out.pr2->torso_min_m() << ", " << out.pr2->torso_max_m() << "] m";
      throw std::invalid_argument(message.str());
    }
    out.scene.start_view.base_angle_rad = theta;
    out.scene.start_view.torso_m = h;
  }
  const planner::ObjectDatabase database = planner::ObjectDatabase::Load(
      db_dir.empty() ? planner::DefaultObjectDatabaseDir() : std::filesystem::path(db_dir));
  const sim::ObjectCatalog catalog = sim::ObjectCatalog::FromDatabase(database);
  out.world = std::make_unique<sim::World>(sim::World::Build(out.scene, catalog, *out.pr2));
  return out;
}

int TargetBodyId(const sim::WorldGeometry& geometry, const std::string& name) {
  if (name.empty()) return -1;
  for (const sim::BodyGeometry& body : geometry.bodies) {
    if (body.kind == sim::BodyKind::kObject && body.name == name) return body.body_id;
  }
  return -1;
}

}  // namespace vantage::tools
