// `vantage scene`: build a scene (from a seed and an object count, or from a scene file), drop
// and settle its objects in the Bullet world, and write the settled scene.

#include <iostream>
#include <random>

#include "planner/objects/object_database.h"
#include "sim/robot/pr2.h"
#include "sim/world/world.h"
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
};

int RunScene(const SceneArgs& args) {
  sim::Scene scene;
  if (!args.in.empty()) scene = sim::LoadScene(args.in);
  if (args.seed_given || args.in.empty()) scene.seed = args.seed;
  if (args.in.empty() && args.table == "rectangular") {
    scene.table.shape = sim::TableSpec::Shape::kRectangular;
  }

  sim::ObjectCatalog catalog;
  std::vector<std::string> drop_classes;
  if (args.test_shapes) {
    catalog = sim::ObjectCatalog::TestShapes();
    drop_classes = catalog.names();
  } else {
    const planner::ObjectDatabase database = planner::ObjectDatabase::Load(
        args.db.empty() ? planner::DefaultObjectDatabaseDir() : std::filesystem::path(args.db));
    catalog = sim::ObjectCatalog::FromDatabase(database);
    drop_classes = catalog.names();
    for (sim::CatalogObject& shape : [] {
           std::vector<sim::CatalogObject> models;
           const sim::ObjectCatalog shapes = sim::ObjectCatalog::TestShapes();
           for (const std::string& name : shapes.names()) models.push_back(shapes.Find(name));
           return models;
         }()) {
      if (!catalog.Contains(shape.class_name)) catalog.Add(std::move(shape));
    }
  }
  if (!args.classes.empty()) {
    for (const std::string& name : args.classes) catalog.Find(name);  // throws for unknown ones
    drop_classes = args.classes;
  }
  if (args.objects > 0 && drop_classes.empty()) {
    throw std::runtime_error("the object database has no classes to drop");
  }

  // Classes and the target are chosen by a generator of their own, seeded from the scene seed,
  // so that the drop (seeded by the seed itself inside the world) does not depend on them.
  std::mt19937_64 rng(scene.seed ^ 0x9E3779B97F4A7C15ULL);
  auto pick = [&rng](std::size_t n) {
    return static_cast<std::size_t>(static_cast<double>(rng() >> 11) * 0x1.0p-53 *
                                    static_cast<double>(n));
  };
  for (int i = 0; i < args.objects; ++i) {
    sim::SceneObject object;
    object.class_name = drop_classes[pick(drop_classes.size())];
    object.name = object.class_name + "_" + std::to_string(scene.objects.size());
    scene.objects.push_back(object);
  }
  if (scene.target.empty() && !scene.objects.empty()) {
    scene.target = scene.objects[pick(scene.objects.size())].name;
  }

  sim::PackagePaths packages;
  for (const std::string& spec : args.package_paths) packages.AddSpec(spec);
  packages.AddFromEnvironment();
  const sim::Pr2Model pr2 = sim::Pr2Model::Load(
      args.urdf.empty() ? sim::DefaultPr2UrdfPath() : std::filesystem::path(args.urdf), packages);
  sim::WorldOptions options;
  options.settle_timeout_s = args.timeout_s;
  const sim::World world = sim::World::Build(scene, catalog, pr2, options);
  sim::SaveScene(world.SettledScene(), args.out);
  const sim::SettleReport& report = world.build_report();
  std::cout << "settled " << scene.objects.size() << " objects in " << report.simulated_s
            << " s simulated (" << report.steps << " steps at " << options.step_hz << " Hz, "
            << report.redrops << " redrops); target " << scene.target << "\n"
            << "wrote " << args.out << "\n";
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
  cmd->add_option("--timeout", args->timeout_s, "simulated seconds before 'did not settle'")
      ->check(CLI::PositiveNumber)
      ->capture_default_str();
  cmd->callback([&action, args, cmd] {
    args->seed_given = cmd->count("--seed") > 0;
    action = [args] { return RunScene(*args); };
  });
}

}  // namespace vantage::tools
