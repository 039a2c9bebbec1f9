// Wall time to drop and settle 10 objects on the table (World::Build of a scene whose objects
// all have drop specs), with the simulated time it took as counters.
//   bench_settle_bench --benchmark_counters_tabular=true
#include <benchmark/benchmark.h>

#include <filesystem>

#include "planner/objects/object_database.h"
#include "sim/world/world.h"

namespace vantage::sim {
namespace {

const Pr2Model& Pr2() {
  static const Pr2Model model = Pr2Model::LoadDefault();
  return model;
}

Scene DropScene(const ObjectCatalog& catalog, int count, std::uint64_t seed) {
  Scene scene;
  scene.seed = seed;
  const std::vector<std::string> classes = catalog.names();
  for (int i = 0; i < count; ++i) {
    SceneObject object;
    object.class_name = classes[static_cast<std::size_t>(i) % classes.size()];
    object.name = object.class_name + "_" + std::to_string(i);
    scene.objects.push_back(object);
  }
  return scene;
}

void Run(benchmark::State& state, const ObjectCatalog& catalog, const WorldOptions& options) {
  const int count = static_cast<int>(state.range(0));
  std::uint64_t seed = 1;
  // Kitchen classes are up to 0.27 m across: ten of them do not fit a 0.5 m round table
  // (most drops end in piles that creep for over 10 s); they get a 0.8 m table and a 1 m
  // spread of spawn heights.
  const bool kitchen = !catalog.Contains("test_box");
  double failed = 0.0;
  double simulated_s = 0.0;
  double steps = 0.0;
  double redrops = 0.0;
  for (auto _ : state) {
    // A new seed each iteration: the figure is a mean over drops, not one lucky layout.
    Scene scene = DropScene(catalog, count, seed++);
    if (kitchen) {
      scene.table.radius_m = 0.8;
      scene.drop.height_range_m = 1.0;
    }
    try {
      const World world = World::Build(scene, catalog, Pr2(), options);
      simulated_s += world.build_report().simulated_s;
      steps += world.build_report().steps;
      redrops += world.build_report().redrops;
      benchmark::DoNotOptimize(world.time_s());
    } catch (const std::runtime_error&) {
      failed += 1.0;  // did not settle in time, or objects kept falling off: counted, not hidden
    }
  }
  const double n = static_cast<double>(state.iterations());
  state.counters["sim_s"] = simulated_s / n;
  state.counters["steps"] = steps / n;
  state.counters["redrops"] = redrops / n;
  state.counters["failed"] = failed / n;
}

void BM_SettleTestShapes(benchmark::State& state) {
  static const ObjectCatalog catalog = ObjectCatalog::TestShapes();
  Run(state, catalog, WorldOptions());
}
BENCHMARK(BM_SettleTestShapes)->Arg(10)->Unit(benchmark::kMillisecond)->Iterations(20);

const ObjectCatalog* Database() {
  static const ObjectCatalog* catalog = []() -> const ObjectCatalog* {
    const std::filesystem::path dir = planner::DefaultObjectDatabaseDir();
    if (!std::filesystem::is_directory(dir)) return nullptr;
    static const ObjectCatalog loaded =
        ObjectCatalog::FromDatabase(planner::ObjectDatabase::Load(dir));
    return loaded.empty() ? nullptr : &loaded;
  }();
  return catalog;
}

// Database classes, one reduced convex hull each (the default).
void BM_SettleDatabaseHulls(benchmark::State& state) {
  if (Database() == nullptr) {
    state.SkipWithError("no object database (assets/objects)");
    return;
  }
  Run(state, *Database(), WorldOptions());
}
BENCHMARK(BM_SettleDatabaseHulls)->Arg(10)->Unit(benchmark::kMillisecond)->Iterations(20);

// Database classes with full hulls and Bullet's default contacts: the reference setting.
void BM_SettleDatabaseFullHullsDefaultContacts(benchmark::State& state) {
  if (Database() == nullptr) {
    state.SkipWithError("no object database (assets/objects)");
    return;
  }
  WorldOptions options;
  options.max_hull_vertices = 100000;
  options.multipoint_iterations = 0;
  options.polyhedral_contacts = false;
  Run(state, *Database(), options);
}
BENCHMARK(BM_SettleDatabaseFullHullsDefaultContacts)
    ->Arg(10)
    ->Unit(benchmark::kMillisecond)
    ->Iterations(10);

// Database classes as their convex decomposition pieces.
void BM_SettleDatabaseDecomposition(benchmark::State& state) {
  if (Database() == nullptr) {
    state.SkipWithError("no object database (assets/objects)");
    return;
  }
  WorldOptions options;
  options.use_decomposition = true;
  Run(state, *Database(), options);
}
BENCHMARK(BM_SettleDatabaseDecomposition)->Arg(10)->Unit(benchmark::kMillisecond)->Iterations(3);

}  // namespace
}  // namespace vantage::sim

BENCHMARK_MAIN();
