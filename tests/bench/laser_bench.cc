// Rays per second of the laser's default sweep (PR2 preset: 640 beams × 400 lines = 256,000
// rays) over a 10-object scene with a robot, on 1 and 2 threads, for each ray backend.
//
//   build-*/bench/bench_laser_bench --benchmark_counters_tabular=true
//
// - BM_Sweep: the whole Sweep (ray casts, range noise, assembling the Scan).
// - BM_Cast: only the ray casts of the same sweep (RayScene::CastBatch).
// - BM_BvhVersusEmbree (when built with Embree 3, libembree-dev): each iteration casts the same
//   rays with the bvh backend and with Embree's single-ray rtcIntersect1 on the same triangles,
//   one after the other, so that both see the same machine load; counters give each one's
//   rays per wall second and per CPU second and the ratio bvh / Embree.
// Counters ending in "/cpu-s" divide by the process CPU time (all threads), so they do not
// depend on how busy the machine is; "rays/s" divides by wall time. The load average at the
// start and end of the run is printed in the context.

#include <benchmark/benchmark.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <ctime>
#include <fstream>
#include <string>
#include <thread>
#include <vector>

#include "sim/laser/laser.h"
#include "tests/sim/laser/test_scenes.h"

#ifdef VANTAGE_HAVE_EMBREE
#include <embree3/rtcore.h>
#endif

namespace vantage::sim {
namespace {

std::string LoadAverage() {
  std::ifstream in("/proc/loadavg");
  std::string one, five, fifteen;
  in >> one >> five >> fifteen;
  return one + " " + five + " " + fifteen + " (1, 5, 15 min; " +
         std::to_string(std::thread::hardware_concurrency()) + " cores)";
}

double ProcessCpuSeconds() {
  timespec ts{};
  clock_gettime(CLOCK_PROCESS_CPUTIME_ID, &ts);
  return static_cast<double>(ts.tv_sec) + 1e-9 * static_cast<double>(ts.tv_nsec);
}

double WallSeconds() {
  return std::chrono::duration<double>(std::chrono::steady_clock::now().time_since_epoch()).count();
}

struct Fixture {
  WorldGeometry geometry;
  LaserParams params;
  std::vector<Eigen::Isometry3d> poses;
  std::vector<Ray> rays;  // the sweep's rays, line by line, beam by beam
  explicit Fixture(const std::string& preset) : params(LaserPreset(preset)) {
    geometry = testing::ClutteredTable(10);
    const Eigen::Isometry3d X_WBase = testing::BasePose(0.4, 1.1);
    testing::AddRobot(geometry, X_WBase, 100);
    poses = testing::LaserPoses(X_WBase, 0.15, TiltAngles(params));
    for (const Eigen::Isometry3d& X_WL : poses) {
      for (int i = 0; i < params.beams; ++i) {
        Ray ray;
        ray.origin_W = X_WL.translation();
        ray.direction_W = X_WL.linear() * BeamDirection_L(params, i);
        ray.t_min = params.range_min_m;
        ray.t_max = params.range_max_m;
        rays.push_back(ray);
      }
    }
  }
};

// The PR2 simulator's sweep (640 × 400 = 256,000 rays) or the UTM-30LX's (1081 × 400 =
// 432,400 rays, the size of the anchors).
const Fixture& Scene(const std::string& preset = "pr2") {
  static const Fixture pr2("pr2");
  static const Fixture utm30lx("utm30lx");
  return preset == "pr2" ? pr2 : utm30lx;
}

// Sets the rate counters from the rays cast per iteration and the process CPU time spent.
void SetRayCounters(benchmark::State& state, double rays_per_iteration, double cpu_s) {
  const double total = rays_per_iteration * static_cast<double>(state.iterations());
  state.counters["rays/s"] =
      benchmark::Counter(rays_per_iteration, benchmark::Counter::kIsIterationInvariantRate);
  state.counters["rays/cpu-s"] = total / cpu_s;
}

void BM_Sweep(benchmark::State& state, RayBackend backend) {
  const Fixture& f = Scene();
  const RayScene scene(f.geometry, backend);
  const int threads = static_cast<int>(state.range(0));
  std::size_t points = 0;
  const double cpu0 = ProcessCpuSeconds();
  for (auto _ : state) {
    const SweepResult sweep = Sweep(scene, f.geometry, f.params, f.poses, 1, threads);
    points = sweep.scan.p_W.size();
    benchmark::DoNotOptimize(sweep.scan.p_W.data());
  }
  SetRayCounters(state, static_cast<double>(f.params.rays_per_sweep()), ProcessCpuSeconds() - cpu0);
  state.counters["points"] = static_cast<double>(points);
  state.counters["triangles"] = scene.triangle_count();
}

void BM_Cast(benchmark::State& state, RayBackend backend) {
  const Fixture& f = Scene();
  const RayScene scene(f.geometry, backend);
  const int threads = static_cast<int>(state.range(0));
  std::vector<RayHit> hits(f.rays.size());
  const double cpu0 = ProcessCpuSeconds();
  for (auto _ : state) {
    scene.CastBatch(f.rays, hits, threads);
    benchmark::DoNotOptimize(hits.data());
  }
  SetRayCounters(state, static_cast<double>(f.rays.size()), ProcessCpuSeconds() - cpu0);
  int hit_count = 0;
  for (const RayHit& h : hits) hit_count += h.hit() ? 1 : 0;
  state.counters["hits"] = hit_count;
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
BENCHMARK_CAPTURE(BM_Cast, bvh, RayBackend::kBvh)
    ->Arg(1)
    ->Arg(2)
    ->UseRealTime()
    ->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(BM_Cast, bullet, RayBackend::kBullet)
    ->Arg(1)
    ->Arg(2)
    ->UseRealTime()
    ->Unit(benchmark::kMillisecond);

#ifdef VANTAGE_HAVE_EMBREE

// The world's triangles in W, one Embree geometry per body (geomID = body index), as the bvh
// backend sees them (single precision, poses baked in).
class EmbreeScene {
 public:
  explicit EmbreeScene(const WorldGeometry& geometry) {
    device_ = rtcNewDevice("threads=1");
    scene_ = rtcNewScene(device_);
    rtcSetSceneBuildQuality(scene_, RTC_BUILD_QUALITY_HIGH);
    for (std::size_t b = 0; b < geometry.bodies.size(); ++b) {
      const BodyGeometry& body = geometry.bodies[b];
      const TriangleMesh& mesh = *body.mesh;
      RTCGeometry g = rtcNewGeometry(device_, RTC_GEOMETRY_TYPE_TRIANGLE);
      auto* v = static_cast<float*>(rtcSetNewGeometryBuffer(g, RTC_BUFFER_TYPE_VERTEX, 0,
                                                            RTC_FORMAT_FLOAT3, 3 * sizeof(float),
                                                            mesh.vertices_M.size()));
      for (std::size_t i = 0; i < mesh.vertices_M.size(); ++i) {
        const Eigen::Vector3f p = (body.X_WB * mesh.vertices_M[i]).cast<float>();
        v[3 * i] = p.x();
        v[3 * i + 1] = p.y();
        v[3 * i + 2] = p.z();
      }
      auto* t = static_cast<unsigned*>(
          rtcSetNewGeometryBuffer(g, RTC_BUFFER_TYPE_INDEX, 0, RTC_FORMAT_UINT3,
                                  3 * sizeof(unsigned), mesh.triangles.size()));
      for (std::size_t i = 0; i < mesh.triangles.size(); ++i) {
        for (int k = 0; k < 3; ++k) t[3 * i + k] = mesh.triangles[i][k];
      }
      rtcCommitGeometry(g);
      rtcAttachGeometryByID(scene_, g, static_cast<unsigned>(b));
      rtcReleaseGeometry(g);
    }
    rtcCommitScene(scene_);
  }
  ~EmbreeScene() {
    rtcReleaseScene(scene_);
    rtcReleaseDevice(device_);
  }
  EmbreeScene(const EmbreeScene&) = delete;
  EmbreeScene& operator=(const EmbreeScene&) = delete;

  RayHit Cast(const Ray& ray) const {
    RTCIntersectContext context;
    rtcInitIntersectContext(&context);
    RTCRayHit rh{};
    rh.ray.org_x = static_cast<float>(ray.origin_W.x());
    rh.ray.org_y = static_cast<float>(ray.origin_W.y());
    rh.ray.org_z = static_cast<float>(ray.origin_W.z());
    rh.ray.dir_x = static_cast<float>(ray.direction_W.x());
    rh.ray.dir_y = static_cast<float>(ray.direction_W.y());
    rh.ray.dir_z = static_cast<float>(ray.direction_W.z());
    rh.ray.tnear = static_cast<float>(ray.t_min);
    rh.ray.tfar = static_cast<float>(ray.t_max);
    rh.ray.mask = 0xFFFFFFFFU;
    rh.hit.geomID = RTC_INVALID_GEOMETRY_ID;
    rtcIntersect1(scene_, &context, &rh);
    RayHit hit;
    if (rh.hit.geomID != RTC_INVALID_GEOMETRY_ID) {
      hit.body_index = static_cast<int>(rh.hit.geomID);
      hit.distance_m = rh.ray.tfar;
    }
    return hit;
  }

  // Contiguous blocks of rays per thread, as RayScene::CastBatch does.
  void CastBatch(const std::vector<Ray>& rays, std::vector<RayHit>& hits, int threads) const {
    const std::size_t n = rays.size();
    auto block = [&](int w) {
      const std::size_t begin = n * w / threads, end = n * (w + 1) / threads;
      for (std::size_t i = begin; i < end; ++i) hits[i] = Cast(rays[i]);
    };
    std::vector<std::jthread> pool;
    for (int w = 1; w < threads; ++w) pool.emplace_back(block, w);
    block(0);
  }

 private:
  RTCDevice device_ = nullptr;
  RTCScene scene_ = nullptr;
};

void BM_BvhVersusEmbree(benchmark::State& state, const std::string& preset) {
  const Fixture& f = Scene(preset);
  const RayScene bvh(f.geometry, RayBackend::kBvh);
  const EmbreeScene embree(f.geometry);
  const int threads = static_cast<int>(state.range(0));
  std::vector<RayHit> ours(f.rays.size()), theirs(f.rays.size());
  double ours_wall = 0, ours_cpu = 0, theirs_wall = 0, theirs_cpu = 0;
  for (auto _ : state) {
    double w0 = WallSeconds(), c0 = ProcessCpuSeconds();
    bvh.CastBatch(f.rays, ours, threads);
    ours_wall += WallSeconds() - w0;
    ours_cpu += ProcessCpuSeconds() - c0;
    w0 = WallSeconds();
    c0 = ProcessCpuSeconds();
    embree.CastBatch(f.rays, theirs, threads);
    theirs_wall += WallSeconds() - w0;
    theirs_cpu += ProcessCpuSeconds() - c0;
    benchmark::DoNotOptimize(ours.data());
    benchmark::DoNotOptimize(theirs.data());
  }
  const double rays = static_cast<double>(f.rays.size()) * static_cast<double>(state.iterations());
  state.counters["bvh_Mrays/s"] = rays / ours_wall * 1e-6;
  state.counters["embree_Mrays/s"] = rays / theirs_wall * 1e-6;
  state.counters["ratio"] = theirs_wall / ours_wall;
  state.counters["bvh_Mrays/cpu-s"] = rays / ours_cpu * 1e-6;
  state.counters["embree_Mrays/cpu-s"] = rays / theirs_cpu * 1e-6;
  state.counters["ratio_cpu"] = theirs_cpu / ours_cpu;
  // The two agree on the same triangles: same body, distances within 0.1 mm.
  int disagree = 0;
  double max_difference_m = 0.0;
  for (std::size_t i = 0; i < ours.size(); ++i) {
    if (ours[i].body_index != theirs[i].body_index) {
      ++disagree;
    } else if (ours[i].hit()) {
      max_difference_m =
          std::max(max_difference_m, std::abs(ours[i].distance_m - theirs[i].distance_m));
    }
  }
  state.counters["disagree"] = disagree;
  state.counters["max_diff_mm"] = 1e3 * max_difference_m;
}
BENCHMARK_CAPTURE(BM_BvhVersusEmbree, pr2, std::string("pr2"))
    ->Arg(1)
    ->Arg(2)
    ->Unit(benchmark::kMillisecond)
    ->UseRealTime();
BENCHMARK_CAPTURE(BM_BvhVersusEmbree, utm30lx, std::string("utm30lx"))
    ->Arg(1)
    ->Arg(2)
    ->Unit(benchmark::kMillisecond)
    ->UseRealTime();

#endif  // VANTAGE_HAVE_EMBREE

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

int main(int argc, char** argv) {
  benchmark::AddCustomContext("load_average_at_start", vantage::sim::LoadAverage());
#ifdef VANTAGE_HAVE_EMBREE
  benchmark::AddCustomContext("embree", "Embree 3 (rtcIntersect1, single ray)");
#else
  benchmark::AddCustomContext("embree", "not built (install libembree-dev and reconfigure)");
#endif
  benchmark::Initialize(&argc, argv);
  if (benchmark::ReportUnrecognizedArguments(argc, argv)) return 1;
  benchmark::RunSpecifiedBenchmarks();
  benchmark::Shutdown();
  std::printf("load average at the end: %s\n", vantage::sim::LoadAverage().c_str());
  return 0;
}
