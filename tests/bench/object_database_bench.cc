// Loading the object database (issue target: the whole database in at most 50 ms).
#include <benchmark/benchmark.h>

#include "planner/objects/object_database.h"
#include "tests/test_support.h"

namespace {

const std::filesystem::path kAssets = vantage::testing::SourceDir() / "assets" / "objects";

void BM_LoadObjectDatabase(benchmark::State& state) {
  for (auto _ : state) {
    const auto db = vantage::planner::ObjectDatabase::Load(kAssets);
    benchmark::DoNotOptimize(db.classes().data());
  }
  state.SetLabel(std::to_string(vantage::planner::ObjectDatabase::Load(kAssets).classes().size()) +
                 " classes");
}
BENCHMARK(BM_LoadObjectDatabase)->Unit(benchmark::kMillisecond);

void BM_LoadOneClass(benchmark::State& state) {
  for (auto _ : state) {
    benchmark::DoNotOptimize(vantage::planner::LoadObjectClass(kAssets / "mug").cloud.p_O.data());
  }
}
BENCHMARK(BM_LoadOneClass)->Unit(benchmark::kMillisecond);

void BM_ReadTemplateCloud(benchmark::State& state) {
  for (auto _ : state) {
    benchmark::DoNotOptimize(
        vantage::planner::ReadTemplateCloud(kAssets / "mug" / "template.pcd").p_O.data());
  }
}
BENCHMARK(BM_ReadTemplateCloud)->Unit(benchmark::kMillisecond);

}  // namespace

BENCHMARK_MAIN();
