// Conversions on the sim ↔ planner seam, which the laser and scoring loops call per ray/body.
#include <benchmark/benchmark.h>

#include "planner/core/pose.h"
#include "sim/core/convert.h"

namespace {

void BM_WrapAngle(benchmark::State& state) {
  double angle = -50.0;
  for (auto _ : state) {
    benchmark::DoNotOptimize(vantage::planner::WrapAngle(angle));
    angle += 0.37;
  }
}
BENCHMARK(BM_WrapAngle);

void BM_IsometryToBulletAndBack(benchmark::State& state) {
  const Eigen::Isometry3d X = vantage::planner::ToIsometry({0.1, 0.2, 0.3}, 0.75);
  for (auto _ : state) {
    benchmark::DoNotOptimize(vantage::sim::ToEigen(vantage::sim::ToBullet(X)));
  }
}
BENCHMARK(BM_IsometryToBulletAndBack);

}  // namespace

BENCHMARK_MAIN();
