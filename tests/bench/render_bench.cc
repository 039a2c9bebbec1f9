// Snapshot time at 640×480 on whatever OSMesa gives (llvmpipe here): the 10-object scene with a
// robot, plain and with a full default sweep's points overlaid, plus PNG encoding. One renderer
// (one GL context) per benchmark, reused across iterations as an episode does. "Time" is wall
// time, "CPU" the main thread's (llvmpipe rasterises on its own threads); the load average at
// the start is in the context.
//
//   build-*/bench/bench_render_bench

#include <benchmark/benchmark.h>

#include <fstream>
#include <iostream>
#include <string>

#include "sim/laser/laser.h"
#include "sim/render/snapshot.h"
#include "tests/sim/laser/test_scenes.h"

namespace vantage::sim {
namespace {

struct Fixture {
  WorldGeometry geometry;
  SnapshotOverlays overlays;
  Fixture() {
    geometry = testing::ClutteredTable(10);
    const Eigen::Isometry3d X_WBase = testing::BasePose(-0.6, 1.0);
    testing::AddRobot(geometry, X_WBase, 100);
    const LaserParams params;
    const auto poses = testing::LaserPoses(X_WBase, 0.15, TiltAngles(params));
    const SweepResult sweep = Sweep(geometry, params, poses, 1, 2);
    overlays.points_W = sweep.scan.p_W;
    for (int id : sweep.hit_body_id) overlays.point_is_target.push_back(id == 10);
    overlays.sensor_origins_W = {poses.front().translation()};
  }
};

const Fixture& Scene() {
  static const Fixture fixture;
  return fixture;
}

void BM_Snapshot(benchmark::State& state, bool with_points) {
  const Fixture& f = Scene();
  SnapshotRenderer renderer(640, 480);
  state.SetLabel(renderer.renderer_name());
  const SnapshotOverlays none;
  const Camera camera = OverviewCamera(f.geometry);
  for (auto _ : state) {
    const Image image = renderer.Render(f.geometry, camera, with_points ? f.overlays : none);
    benchmark::DoNotOptimize(image.rgb.data());
  }
  state.counters["points"] = with_points ? static_cast<double>(f.overlays.points_W.size()) : 0.0;
}
BENCHMARK_CAPTURE(BM_Snapshot, plain_640x480, false)->Unit(benchmark::kMillisecond)->UseRealTime();
BENCHMARK_CAPTURE(BM_Snapshot, points_640x480, true)->Unit(benchmark::kMillisecond)->UseRealTime();

void BM_EncodePng(benchmark::State& state) {
  const Fixture& f = Scene();
  SnapshotRenderer renderer(640, 480);
  const Image image = renderer.Render(f.geometry, OverviewCamera(f.geometry), f.overlays);
  for (auto _ : state) {
    const std::string png = EncodePng(image);
    benchmark::DoNotOptimize(png.data());
  }
}
BENCHMARK(BM_EncodePng)->Unit(benchmark::kMillisecond);

}  // namespace
}  // namespace vantage::sim

int main(int argc, char** argv) {
  std::ifstream loadavg("/proc/loadavg");
  std::string one, five, fifteen;
  loadavg >> one >> five >> fifteen;
  benchmark::AddCustomContext("load_average_at_start", one + " " + five + " " + fifteen);
  benchmark::Initialize(&argc, argv);
  if (benchmark::ReportUnrecognizedArguments(argc, argv)) return 1;
  benchmark::RunSpecifiedBenchmarks();
  benchmark::Shutdown();
  return 0;
}
