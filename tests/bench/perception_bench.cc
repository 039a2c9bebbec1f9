// Registration of the whole object database to one target view (issue 6 target: ≤ 300 ms on
// 2 cores), next to its parts. The database is assets/objects when it loads, else three
// hand-made classes; the view is a synthetic partial view of the first class's template.
#include <benchmark/benchmark.h>

#include <cstdlib>
#include <iostream>

#include "planner/perception/perception.h"
#include "tests/planner/perception/synthetic.h"

namespace {

using namespace vantage::planner;

const std::vector<ObjectClass>& Classes() {
  static const std::vector<ObjectClass> classes = [] {
    try {
      const ObjectDatabase db = ObjectDatabase::Load(DefaultObjectDatabaseDir());
      if (!db.classes().empty()) return db.classes();
    } catch (const std::exception& e) {
      std::cerr << "perception_bench: " << e.what() << "; using hand-made classes\n";
    }
    return std::vector<ObjectClass>{vantage::testing::MakeCup("mug", 0.04, 0.1, true),
                                    vantage::testing::MakeCup("can", 0.033, 0.125, false),
                                    vantage::testing::MakeBox("box", 0.14, 0.07, 0.1)};
  }();
  return classes;
}

// The mug when the database has one (a handle: the hardest case), else the first class.
const ObjectClass& Target() {
  for (const auto& c : Classes()) {
    if (c.name == "mug") return c;
  }
  return Classes()[0];
}

const Observation& View() {
  static const Observation obs = [] {
    const Eigen::Vector3d sensor(-0.9, 0.1, 1.5);
    const ObjectClass& c = Target();
    const Eigen::Isometry3d X_WO =
        ToIsometry(PlanarPose{0.02, -0.01, 0.7}, 0.7) * c.stable_poses.at(0).X_PO();
    const auto pts = vantage::testing::PartialView(c, X_WO, sensor, 0.001, 1);
    Eigen::Vector3d centroid = Eigen::Vector3d::Zero();
    for (const auto& p : pts) centroid += p;
    centroid /= static_cast<double>(pts.size());
    Eigen::Vector3d hint = pts.front();  // the view point nearest the centroid
    for (const auto& p : pts) {
      if ((p - centroid).norm() < (hint - centroid).norm()) hint = p;
    }
    const Segmentation seg = Segment(vantage::testing::MakeScan(pts, sensor), hint, {});
    if (seg.status != PerceptionStatus::kOk) std::cerr << "segmentation: " << seg.message << "\n";
    return seg.observation;
  }();
  return obs;
}

// $VANTAGE_PERCEPTION_PARAMS (a YAML file) overrides the defaults, for tuning.
PerceptionParams BenchParams() {
  const char* file = std::getenv("VANTAGE_PERCEPTION_PARAMS");
  return file != nullptr && *file != '\0' ? LoadPerceptionParams(file) : PerceptionParams{};
}

void BM_GenerateHypotheses(benchmark::State& state) {
  PerceptionParams params = BenchParams();
  params.threads = static_cast<int>(state.range(0));
  const PreparedDatabase prepared = PrepareDatabase(Classes(), params);
  int poses = 0;
  for (const auto& c : Classes()) poses += static_cast<int>(c.stable_poses.size());
  std::size_t hypotheses = 0;
  int pruned = 0, icp_iterations = 0;
  for (auto _ : state) {
    const HypothesisSet set = GenerateHypotheses(View(), Classes(), prepared, params);
    hypotheses = set.hypotheses.size();
    pruned = icp_iterations = 0;
    for (const PlanarRegistration& r : set.registrations) {
      pruned += r.pruned ? 1 : 0;
      icp_iterations += r.icp_iterations;
    }
    benchmark::DoNotOptimize(set);
  }
  state.counters["pruned_poses"] = pruned;
  state.counters["icp_iterations"] = icp_iterations;
  state.counters["classes"] = static_cast<double>(Classes().size());
  state.counters["stable_poses"] = poses;
  state.counters["target_points"] = static_cast<double>(View().target_W.size());
  state.counters["hypotheses"] = static_cast<double>(hypotheses);
}
// CPU time is that of the whole process (both threads), so on a loaded machine it shows
// whether the work is split without overhead; wall time shows the gain when cores are free.
BENCHMARK(BM_GenerateHypotheses)
    ->Arg(1)
    ->Arg(2)
    ->Unit(benchmark::kMillisecond)
    ->MeasureProcessCPUTime()
    ->UseRealTime();

// The offline part (model FPFH, grids, near tables of every stable pose), once per run.
void BM_PrepareDatabase(benchmark::State& state) {
  PerceptionParams params = BenchParams();
  params.threads = static_cast<int>(state.range(0));
  for (auto _ : state) benchmark::DoNotOptimize(PrepareDatabase(Classes(), params));
}
BENCHMARK(BM_PrepareDatabase)
    ->Arg(1)
    ->Arg(2)
    ->Unit(benchmark::kMillisecond)
    ->MeasureProcessCPUTime()
    ->UseRealTime();

void BM_RegisterOnePose(benchmark::State& state) {
  const PerceptionParams params;
  const RegistrationModel model = PrepareModel(Target(), 0, params);
  const RegistrationTarget target = PrepareTarget(View(), params);
  for (auto _ : state) benchmark::DoNotOptimize(RegisterPlanar(target, model, 0, params, 7));
}
BENCHMARK(BM_RegisterOnePose)->Unit(benchmark::kMillisecond);

void BM_Segment(benchmark::State& state) {
  const Eigen::Vector3d sensor(-0.9, 0.1, 1.5);
  const ObjectClass& c = Target();
  const Eigen::Isometry3d X_WO =
      ToIsometry(PlanarPose{0.02, -0.01, 0.7}, 0.7) * c.stable_poses.at(0).X_PO();
  const Scan scan =
      vantage::testing::MakeScan(vantage::testing::PartialView(c, X_WO, sensor, 0.001, 1), sensor);
  const Eigen::Vector3d hint = scan.p_W.back();  // an object point
  for (auto _ : state) benchmark::DoNotOptimize(Segment(scan, hint, {}));
  state.counters["scan_points"] = static_cast<double>(scan.p_W.size());
}
BENCHMARK(BM_Segment)->Unit(benchmark::kMillisecond);

}  // namespace

BENCHMARK_MAIN();
