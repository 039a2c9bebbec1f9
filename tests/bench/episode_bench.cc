// Wall time of one closed-loop episode per paper scene (assets/scenes/paper_scene_*.yaml),
// without rendering, snapshots or plots: settle, sweeps, perception, decision, moves, scoring.
// Counters: cpu_s (CPU seconds of all threads per episode), observations and the result
// (1 = success) of the last iteration, and the
// episode's own split of its wall time (settle / scan / perception / decision, seconds).
//   bench_episode_bench --benchmark_counters_tabular=true
// The target is a median of at most 2 s per paper scene episode. `episode/...` pays
// everything per episode, as a lone `vantage episode` does (loading the class meshes for the
// catalog and preparing the database for registration); `episode_warm/...` shares those across
// iterations (sim::PreparationCache, a prebuilt catalog), as a campaign's forked workers do.
#include <benchmark/benchmark.h>
#include <sys/resource.h>
#include <unistd.h>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <optional>

#include "planner/objects/object_database.h"
#include "sim/episode/episode.h"
#include "sim/world/object_catalog.h"
#include "sim/world/scene.h"

#ifndef VANTAGE_SOURCE_DIR
#error "VANTAGE_SOURCE_DIR must be defined"
#endif

namespace vantage::sim {
namespace {

double ProcessCpuSeconds() {
  rusage usage{};
  ::getrusage(RUSAGE_SELF, &usage);
  auto seconds = [](const timeval& t) { return t.tv_sec + 1e-6 * t.tv_usec; };
  return seconds(usage.ru_utime) + seconds(usage.ru_stime);
}

void BM_PaperSceneEpisode(benchmark::State& state, const std::string& scene_file,
                          const std::string& policy, bool warm) {
  const std::filesystem::path path = std::filesystem::path(VANTAGE_SOURCE_DIR) / scene_file;
  if (!std::filesystem::exists(path)) {
    state.SkipWithError((path.string() + " does not exist").c_str());
    return;
  }
  const planner::ObjectDatabase db = planner::ObjectDatabase::Load(
      std::filesystem::path(VANTAGE_SOURCE_DIR) / "assets" / "objects");
  const Pr2Model pr2 = Pr2Model::LoadDefault();
  const Scene scene = LoadScene(path);
  // Per process: two benches running at once must not remove each other's directory.
  const std::filesystem::path out =
      std::filesystem::temp_directory_path() /
      ("vantage_episode_bench_" + std::to_string(::getpid()) + "_" + policy);
  EpisodeOptions options;
  options.scene_name = path.stem().string();
  options.policy = policy;
  options.out_dir = out;
  PreparationCache preparations;
  std::optional<ObjectCatalog> catalog;
  if (warm) {
    catalog = ObjectCatalog::FromDatabase(db);
    options.catalog = &*catalog;
    options.preparations = &preparations;
    preparations.Get(db, EpisodePerceptionParams(options));
  }
  EpisodeSummary summary;
  const double cpu_before = ProcessCpuSeconds();
  for (auto _ : state) {
    if (!warm) {
      // What a lone `vantage episode` does: start the database preparation, load the catalog's
      // meshes meanwhile, run the episode (whose first registration waits for the preparation).
      PreparationCache own_preparations;
      own_preparations.Start(db, EpisodePerceptionParams(options));
      const ObjectCatalog own = ObjectCatalog::FromDatabase(db);
      options.catalog = &own;
      options.preparations = &own_preparations;
      summary = RunEpisode(scene, options, db, pr2, nullptr);
      options.catalog = nullptr;
      options.preparations = nullptr;
    } else {
      summary = RunEpisode(scene, options, db, pr2, nullptr);
    }
  }
  // CPU time of every thread per episode: less sensitive than wall time to a busy machine.
  state.counters["cpu_s"] = (ProcessCpuSeconds() - cpu_before) / state.iterations();
  state.counters["observations"] = summary.observations;
  state.counters["success"] = summary.outcome == Outcome::kSuccess ? 1.0 : 0.0;
  std::ifstream in(summary.episode_json);
  const nlohmann::json j = nlohmann::json::parse(in);
  for (const char* key : {"settle_s", "scan_s", "perception_s", "decision_s"}) {
    state.counters[key] = j["timings"][key].get<double>();
  }
  std::filesystem::remove_all(out);
}

void Register() {
  for (int k = 1; k <= 4; ++k) {
    const std::string file = "assets/scenes/paper_scene_" + std::to_string(k) + ".yaml";
    if (!std::filesystem::exists(std::filesystem::path(VANTAGE_SOURCE_DIR) / file)) continue;
    for (const bool warm : {false, true}) {
      for (const std::string policy : {"greedy", "bfs"}) {
        benchmark::RegisterBenchmark(
            ((warm ? "episode_warm/paper_scene_" : "episode/paper_scene_") + std::to_string(k) +
             "/" + policy)
                .c_str(),
            BM_PaperSceneEpisode, file, policy, warm)
            ->Unit(benchmark::kSecond)
            ->Iterations(3)
            ->UseRealTime()
            ->ComputeStatistics("median", [](const std::vector<double>& v) {
              std::vector<double> s = v;
              std::sort(s.begin(), s.end());
              return s[s.size() / 2];
            });
      }
    }
  }
}

}  // namespace
}  // namespace vantage::sim

int main(int argc, char** argv) {
  vantage::sim::Register();
  benchmark::Initialize(&argc, argv);
  benchmark::RunSpecifiedBenchmarks();
  benchmark::Shutdown();
  return 0;
}
