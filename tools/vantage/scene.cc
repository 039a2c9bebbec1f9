// `vantage scene`: build a scene (from a seed and an object count, or from a scene file), drop
// and settle its objects in the Bullet world and pick a target (sim::GenerateScene, the same
// generator `vantage episode --seed` uses), and write the settled scene.

#include <iostream>

#include "planner/objects/object_database.h"
#include "sim/campaign/campaign.h"
#include "sim/robot/pr2.h"
#include "sim/world/scene_generator.h"
#include "tools/vantage/command.h"

namespace vantage::tools {
namespace {

struct SceneArgs {
  std::string in;
  std::string out;
  std::uint64_t seed = 0;
  bool seed_given = false;
  int objects = 0;
  std::vector<std::string> classes;
  std::string table = "round";
  std::string db;
  bool test_shapes = false;
  std::string urdf;
  std::vector<std::string> package_paths;
  double timeout_s = 10.0;
  std::string visible;
};

int RunScene(const SceneArgs& args) {
  sim::RandomSceneSpec spec;
  spec.objects = args.objects;
  if (!args.in.empty()) spec.base = sim::LoadScene(args.in);
  spec.seed = args.seed_given || !spec.base ? args.seed : spec.base->seed;
  if (!spec.base && args.table == "rectangular") {
    spec.table.shape = sim::TableSpec::Shape::kRectangular;
  }
  if (!args.visible.empty()) {
    const sim::RealRange band = sim::ParseRealRange(args.visible, "--visible");
    spec.visible = std::make_pair(band.lo, band.hi);
  }

  // The catalog: the database's classes (drawn from by default), plus the test shapes so that a
  // scene file may use them; or the test shapes alone.
  sim::ObjectCatalog catalog;
  if (args.test_shapes) {
    catalog = sim::ObjectCatalog::TestShapes();
  } else {
    const planner::ObjectDatabase database = planner::ObjectDatabase::Load(
        args.db.empty() ? planner::DefaultObjectDatabaseDir() : std::filesystem::path(args.db));
    catalog = sim::ObjectCatalog::FromDatabase(database);
    spec.classes = catalog.names();
    if (args.objects > 0 && spec.classes.empty()) {
      throw std::runtime_error("the object database has no classes to drop");
    }
    const sim::ObjectCatalog shapes = sim::ObjectCatalog::TestShapes();
    for (const std::string& name : shapes.names()) {
      if (!catalog.Contains(name)) catalog.Add(shapes.Find(name));
    }
  }
  if (!args.classes.empty()) spec.classes = args.classes;

  sim::PackagePaths packages;
  for (const std::string& path_spec : args.package_paths) packages.AddSpec(path_spec);
  packages.AddFromEnvironment();
  const sim::Pr2Model pr2 = sim::Pr2Model::Load(
      args.urdf.empty() ? sim::DefaultPr2UrdfPath() : std::filesystem::path(args.urdf), packages);
  sim::WorldOptions options;
  options.settle_timeout_s = args.timeout_s;
  const sim::GeneratedScene generated =
      sim::GenerateScene(spec, catalog, pr2, sim::LaserPreset("pr2"), 1, options);
  sim::SaveScene(generated.scene, args.out);
  const sim::SettleReport& report = generated.settle;
  std::cout << "settled " << generated.scene.objects.size() << " objects in " << report.simulated_s
            << " s simulated (" << report.steps << " steps at " << options.step_hz << " Hz, "
            << report.redrops << " redrops, " << report.rest_redrops
            << " dropped again to come to rest, " << report.stacked << " stacked, " << report.tilted
            << " tilted)";
  if (generated.rejections.draws > 1) {
    std::cout << "; draw " << generated.rejections.draws << " (seed " << generated.scene.seed
              << "), " << generated.rejections.draws - 1
              << " redrawn: " << generated.rejections.last_error;
  }
  if (generated.rejections.views > 1) {
    std::cout << "; start view " << generated.rejections.views << " tried ("
              << generated.rejections.start_view_collisions
              << " with the robot touching an object, " << generated.rejections.ring_collisions
              << " with a view of the ring touching one)";
  }
  std::cout << "\n";
  if (!generated.scene.target.empty()) {
    std::cout << "target " << generated.scene.target << ", visible fraction "
              << generated.visible_fraction << " from the start view (" << generated.target_points
              << " of " << generated.target_points_alone << " laser points)\n";
  }
  std::cout << "wrote " << args.out << "\n";
  return kExitOk;
}

}  // namespace

void AddSceneCommand(CLI::App& app, Action& action) {
  CLI::App* cmd = app.add_subcommand(
      "scene",
      "drop K objects (or a scene file's objects) on the table, settle them, write the "
      "settled scene");
  auto args = std::make_shared<SceneArgs>();
  cmd->add_option("--out", args->out, "settled scene YAML to write")->required();
  cmd->add_option("--in", args->in, "start from this scene file (its objects, table, view)");
  cmd->add_option("--seed", args->seed, "drop seed (default 0, or the --in file's)");
  cmd->add_option("--objects", args->objects, "number of objects to drop (added to --in's)")
      ->check(CLI::Range(0, 100));
  cmd->add_option("--classes", args->classes, "classes to draw from (default: all)")
      ->delimiter(',');
  cmd->add_option("--table", args->table, "round | rectangular (without --in)")
      ->check(CLI::IsMember({"round", "rectangular"}))
      ->capture_default_str();
  cmd->add_option("--db", args->db, "object database directory (default assets/objects)");
  cmd->add_flag("--test-shapes", args->test_shapes,
                "use the built-in test shapes instead of the object database");
  cmd->add_option("--urdf", args->urdf, "robot URDF (default robots/pr2/pr2.urdf)");
  cmd->add_option("--package-path", args->package_paths,
                  "NAME=DIR for package://NAME/ URIs (repeatable; then $VANTAGE_PACKAGE_PATH)");
  cmd->add_option("--visible", args->visible,
                  "A..B: the target's visible fraction from the start view (default: any > 0)");
  cmd->add_option("--timeout", args->timeout_s, "simulated seconds before 'did not settle'")
      ->check(CLI::PositiveNumber)
      ->capture_default_str();
  cmd->callback([&action, args, cmd] {
    args->seed_given = cmd->count("--seed") > 0;
    action = [args] { return RunScene(*args); };
  });
}

}  // namespace vantage::tools
