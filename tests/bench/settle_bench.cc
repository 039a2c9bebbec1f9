// Wall time to drop and settle 10 objects on the table (World::Build of a scene whose objects
// all have drop specs), a new seed per iteration, with what each drop did as counters:
//   sim_s      simulated seconds until every object was at rest (mean over the iterations)
//   steps      240 Hz steps (mean)
//   unsettled  share of drops that hit the 10 s time-out ("did not settle")
//   off_table  share of drops rejected because objects kept leaving the table
//   tilted     share of stable-spawned objects that came to rest in another orientation
//   stacked    share of objects spawned on another object rather than on the table
//   redrops    objects dropped again after leaving the table (mean per drop)
// Google Benchmark's Time column is wall time, CPU the process's CPU time.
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

struct Setup {
  DropSpec::Orientation orientation = DropSpec::Orientation::kStable;
  double table_radius_m = 0.5;
  std::optional<double> height_range_m;
};

void Run(benchmark::State& state, const ObjectCatalog& catalog, const WorldOptions& options,
         const Setup& setup) {
  const int count = static_cast<int>(state.range(0));
  std::uint64_t seed = 1;
  double unsettled = 0.0;
  double off_table = 0.0;
  double simulated_s = 0.0;
  double steps = 0.0;
  double redrops = 0.0;
  double tilted = 0.0;
  double stacked = 0.0;
  double settled = 0.0;
  for (auto _ : state) {
    // A new seed each iteration: the figure is a mean over drops, not one lucky layout.
    Scene scene = DropScene(catalog, count, seed++);
    scene.table.radius_m = setup.table_radius_m;
    scene.drop.orientation = setup.orientation;
    scene.drop.height_range_m = setup.height_range_m;
    try {
      const World world = World::Build(scene, catalog, Pr2(), options);
      const SettleReport& report = world.build_report();
      simulated_s += report.simulated_s;
      steps += report.steps;
      redrops += report.redrops;
      tilted += report.tilted;
      stacked += report.stacked;
      settled += 1.0;
      benchmark::DoNotOptimize(world.time_s());
    } catch (const SettleError& e) {
      // Counted, not hidden.
      if (std::string(e.what()).find("did not settle") != std::string::npos) {
        unsettled += 1.0;
      } else {
        off_table += 1.0;
      }
    }
  }
  const double n = static_cast<double>(state.iterations());
  const double ok = std::max(settled, 1.0);
  state.counters["sim_s"] = simulated_s / ok;
  state.counters["steps"] = steps / ok;
  state.counters["redrops"] = redrops / ok;
  state.counters["unsettled"] = unsettled / n;
  state.counters["off_table"] = off_table / n;
  state.counters["tilted"] = tilted / (ok * count);
  state.counters["stacked"] = stacked / (ok * count);
}

void BM_SettleTestShapes(benchmark::State& state) {
  static const ObjectCatalog catalog = ObjectCatalog::TestShapes();
  Run(state, catalog, WorldOptions(), Setup{});
}
BENCHMARK(BM_SettleTestShapes)->Arg(10)->Unit(benchmark::kMillisecond)->Iterations(50);

void BM_SettleTestShapesRandomOrientation(benchmark::State& state) {
  static const ObjectCatalog catalog = ObjectCatalog::TestShapes();
  Run(state, catalog, WorldOptions(), Setup{DropSpec::Orientation::kRandom, 0.5, std::nullopt});
}
BENCHMARK(BM_SettleTestShapesRandomOrientation)
    ->Arg(10)
    ->Unit(benchmark::kMillisecond)
    ->Iterations(20);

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

// Ten kitchen objects (the 8 classes, two of them twice) in stable poses on the default
// 0.5 m table: they do not all fit side by side, so some are stacked.
void BM_SettleDatabase(benchmark::State& state) {
  if (Database() == nullptr) {
    state.SkipWithError("no object database (assets/objects)");
    return;
  }
  Run(state, *Database(), WorldOptions(), Setup{});
}
BENCHMARK(BM_SettleDatabase)->Arg(10)->Unit(benchmark::kMillisecond)->Iterations(100);

// The same on a 0.8 m table, where they fit side by side.
void BM_SettleDatabaseWideTable(benchmark::State& state) {
  if (Database() == nullptr) {
    state.SkipWithError("no object database (assets/objects)");
    return;
  }
  Run(state, *Database(), WorldOptions(), Setup{DropSpec::Orientation::kStable, 0.8, {}});
}
BENCHMARK(BM_SettleDatabaseWideTable)->Arg(10)->Unit(benchmark::kMillisecond)->Iterations(100);

// The previous default for comparison: full random orientations dropped from up to 1 m on the
// 0.8 m table (ten free-falling kitchen objects do not fit the 0.5 m one).
void BM_SettleDatabaseRandomOrientation(benchmark::State& state) {
  if (Database() == nullptr) {
    state.SkipWithError("no object database (assets/objects)");
    return;
  }
  Run(state, *Database(), WorldOptions(), Setup{DropSpec::Orientation::kRandom, 0.8, 1.0});
}
BENCHMARK(BM_SettleDatabaseRandomOrientation)
    ->Arg(10)
    ->Unit(benchmark::kMillisecond)
    ->Iterations(20);

// Stable poses with full hulls and Bullet's default contacts: the reference setting.
void BM_SettleDatabaseFullHullsDefaultContacts(benchmark::State& state) {
  if (Database() == nullptr) {
    state.SkipWithError("no object database (assets/objects)");
    return;
  }
  WorldOptions options;
  options.max_hull_vertices = 100000;
  options.multipoint_iterations = 0;
  options.polyhedral_contacts = false;
  Run(state, *Database(), options, Setup{});
}
BENCHMARK(BM_SettleDatabaseFullHullsDefaultContacts)
    ->Arg(10)
    ->Unit(benchmark::kMillisecond)
    ->Iterations(10);

// Database classes as their convex decomposition pieces, stable poses.
void BM_SettleDatabaseDecomposition(benchmark::State& state) {
  if (Database() == nullptr) {
    state.SkipWithError("no object database (assets/objects)");
    return;
  }
  WorldOptions options;
  options.use_decomposition = true;
  Run(state, *Database(), options, Setup{});
}
BENCHMARK(BM_SettleDatabaseDecomposition)->Arg(10)->Unit(benchmark::kMillisecond)->Iterations(3);

}  // namespace
}  // namespace vantage::sim

BENCHMARK_MAIN();
