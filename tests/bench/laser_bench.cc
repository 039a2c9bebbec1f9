// Rays per second of the laser's default sweep (PR2 preset: 640 beams × 400 lines) over a
// 10-object scene with a robot, on 1 and 2 threads, for each ray backend. The counter
// "rays/s" is the figure to compare with the anchors.
//
//   build-*/bench/bench_laser_bench --benchmark_counters_tabular=true

#include <benchmark/benchmark.h>

#include "sim/laser/laser.h"
#include "tests/sim/laser/test_scenes.h"

namespace vantage::sim {
namespace {

struct Fixture {
  WorldGeometry geometry;
  LaserParams params;
  std::vector<Eigen::Isometry3d> poses;
  Fixture() {
    geometry = testing::ClutteredTable(10);
    const Eigen::Isometry3d X_WBase = testing::BasePose(0.4, 1.1);
    testing::AddRobot(geometry, X_WBase, 100);
    poses = testing::LaserPoses(X_WBase, 0.15, TiltAngles(params));
  }
};

const Fixture& Scene() {
  static const Fixture fixture;
  return fixture;
}

void BM_Sweep(benchmark::State& state, RayBackend backend) {
  const Fixture& f = Scene();
  const RayScene scene(f.geometry, backend);
  const int threads = static_cast<int>(state.range(0));
  std::size_t points = 0;
  for (auto _ : state) {
    const SweepResult sweep = Sweep(scene, f.geometry, f.params, f.poses, 1, threads);
    points = sweep.scan.p_W.size();
    benchmark::DoNotOptimize(sweep.scan.p_W.data());
  }
  const double rays = static_cast<double>(f.params.rays_per_sweep());
  state.counters["rays/s"] =
      benchmark::Counter(rays, benchmark::Counter::kIsIterationInvariantRate);
  state.counters["rays"] = rays;
  state.counters["points"] = static_cast<double>(points);
  state.counters["triangles"] = scene.triangle_count();
}

BENCHMARK_CAPTURE(BM_Sweep, bvh, RayBackend::kBvh)
    ->Arg(1)
    ->Arg(2)
    ->UseRealTime()
    ->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(BM_Sweep, bullet, RayBackend::kBullet)
    ->Arg(1)
    ->Arg(2)
    ->UseRealTime()
    ->Unit(benchmark::kMillisecond);

void BM_BuildScene(benchmark::State& state, RayBackend backend) {
  const Fixture& f = Scene();
  for (auto _ : state) {
    const RayScene scene(f.geometry, backend);
    benchmark::DoNotOptimize(&scene);
  }
}
BENCHMARK_CAPTURE(BM_BuildScene, bvh, RayBackend::kBvh)->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(BM_BuildScene, bullet, RayBackend::kBullet)->Unit(benchmark::kMillisecond);

}  // namespace
}  // namespace vantage::sim

BENCHMARK_MAIN();
