// One Step's action selection (issue 7): Δ_f for 48 actions (12 base angles × 4 torso heights)
// over 32 hypotheses of 500 template points each, with three obstacle primitives. Measured with
// the precomputation (ExpectedUtilityModel) included, since the belief changes every step, for
// 1 and 2 threads; and the belief update of the same hypotheses against one observation.
#include <benchmark/benchmark.h>

#include <cmath>
#include <numbers>
#include <random>

#include "planner/decision/actions.h"
#include "planner/decision/belief.h"
#include "planner/decision/utility.h"

namespace vantage::planner {
namespace {

constexpr double kPi = std::numbers::pi;

// Exactly `n` points sampled uniformly by area on a closed cylinder of radius r and height h
// (base at z = 0), plus, when `handle`, a box handle on +x; outward normals.
void Body(int n, double r, double h, bool handle, std::mt19937_64& rng,
          std::vector<Eigen::Vector3d>& p, std::vector<Eigen::Vector3d>& nrm) {
  std::uniform_real_distribution<double> u(0.0, 1.0);
  const double side = 2 * kPi * r * h, disc = kPi * r * r;
  const double hs = handle ? 2 * (0.03 * 0.06) + 0.012 * 0.06 : 0.0;  // two sides + outer face
  const double total = side + 2 * disc + hs;
  for (int i = 0; i < n; ++i) {
    const double pick = u(rng) * total;
    if (pick < side) {
      const double a = 2 * kPi * u(rng);
      p.emplace_back(r * std::cos(a), r * std::sin(a), h * u(rng));
      nrm.emplace_back(std::cos(a), std::sin(a), 0);
    } else if (pick < side + 2 * disc) {
      const double a = 2 * kPi * u(rng), rho = r * std::sqrt(u(rng));
      const bool top = pick < side + disc;
      p.emplace_back(rho * std::cos(a), rho * std::sin(a), top ? h : 0.0);
      nrm.emplace_back(0, 0, top ? 1 : -1);
    } else {
      const double q = (pick - side - 2 * disc) / hs;
      const double z = 0.02 + 0.06 * u(rng);
      if (q < 0.8) {
        const double s = q < 0.4 ? 1.0 : -1.0;
        p.emplace_back(r + 0.03 * u(rng), s * 0.006, z);
        nrm.emplace_back(0, s, 0);
      } else {
        p.emplace_back(r + 0.03, -0.006 + 0.012 * u(rng), z);
        nrm.emplace_back(1, 0, 0);
      }
    }
  }
}

std::vector<Hypothesis> Belief() {
  std::vector<Hypothesis> belief;
  std::mt19937_64 rng(42);
  const struct {
    double r, h;
    bool handle;
  } classes[] = {
      {0.04, 0.10, false}, {0.04, 0.10, true}, {0.045, 0.09, true}, {0.035, 0.12, false}};
  for (int c = 0; c < 4; ++c) {
    std::vector<Eigen::Vector3d> p_O, n_O;
    Body(500, classes[c].r, classes[c].h, classes[c].handle, rng, p_O, n_O);
    for (int k = 0; k < 8; ++k) {
      Hypothesis h;
      h.class_index = c;
      h.symmetric_pose_index = k;
      h.X_WO = Eigen::Isometry3d::Identity();
      h.X_WO.linear() = Eigen::AngleAxisd(k * kPi / 4, Eigen::Vector3d::UnitZ()).toRotationMatrix();
      h.X_WO.translation() = Eigen::Vector3d(0.003 * (c - 1.5), 0.002 * (k % 3), 0.75);
      for (size_t i = 0; i < p_O.size(); ++i) {
        h.cloud_W.push_back(h.X_WO * p_O[i]);
        h.normals_W.push_back(h.X_WO.linear() * n_O[i]);
      }
      h.p = 1.0 / 32.0;
      belief.push_back(std::move(h));
    }
  }
  return belief;
}

std::vector<ObstaclePrimitive> Obstacles() {
  ObstaclePrimitive box;
  box.kind = ObstaclePrimitive::Kind::kBox;
  box.X_WB.translation() = Eigen::Vector3d(-0.15, 0.1, 0.8);
  box.half_extents_m = Eigen::Vector3d(0.03, 0.05, 0.05);
  ObstaclePrimitive cyl;
  cyl.kind = ObstaclePrimitive::Kind::kCylinder;
  cyl.center_W = Eigen::Vector3d(0.05, -0.15, 0.75);
  cyl.radius_m = 0.04;
  cyl.z_min_m = 0.75;
  cyl.z_max_m = 0.9;
  ObstaclePrimitive ball;
  ball.kind = ObstaclePrimitive::Kind::kSphere;
  ball.center_W = Eigen::Vector3d(0.15, 0.12, 0.8);
  ball.radius_m = 0.05;
  ball.z_min_m = 0.75;
  ball.z_max_m = 0.85;
  return {box, cyl, ball};
}

std::vector<ViewPose> Actions() {
  ActionGridParams grid;
  grid.base_steps_each_side = 6;  // 13 angles; drop one to get 12 × 4 = 48
  auto views = MakeActionGrid(grid, {kPi, 0.0});
  views.resize(48);
  return views;
}

void BM_ActionSelection(benchmark::State& state) {
  const int threads = static_cast<int>(state.range(0));
  const auto belief = Belief();
  const auto obstacles = Obstacles();
  const auto views = Actions();
  const BeliefParams params;
  double best = 0.0;
  for (auto _ : state) {
    const ExpectedUtilityModel model(belief, params, threads);
    const auto gains =
        model.EvaluateAll(Probabilities(belief), views, obstacles, SensorRigParams{}, threads);
    best = 0.0;
    for (const auto& g : gains) best = std::max(best, g.gain);
    benchmark::DoNotOptimize(best);
  }
  state.counters["actions"] = static_cast<double>(views.size());
  state.counters["hypotheses"] = static_cast<double>(belief.size());
  state.counters["max_gain"] = best;
}
BENCHMARK(BM_ActionSelection)->Arg(1)->Arg(2)->Unit(benchmark::kMillisecond)->UseRealTime();

// The evaluation alone, with the view-independent model built once outside the loop.
void BM_ActionEvaluationOnly(benchmark::State& state) {
  const int threads = static_cast<int>(state.range(0));
  const auto belief = Belief();
  const BeliefParams params;
  const ExpectedUtilityModel model(belief, params, threads);
  const auto obstacles = Obstacles();
  const auto views = Actions();
  for (auto _ : state) {
    benchmark::DoNotOptimize(
        model.EvaluateAll(Probabilities(belief), views, obstacles, SensorRigParams{}, threads));
  }
}
BENCHMARK(BM_ActionEvaluationOnly)->Arg(1)->Arg(2)->Unit(benchmark::kMillisecond)->UseRealTime();

// The view-independent model alone (the first Step of an episode builds it once).
void BM_ModelBuild(benchmark::State& state) {
  const int threads = static_cast<int>(state.range(0));
  const auto belief = Belief();
  const BeliefParams params;
  for (auto _ : state) {
    const ExpectedUtilityModel model(belief, params, threads);
    benchmark::DoNotOptimize(&model);
  }
}
BENCHMARK(BM_ModelBuild)->Arg(1)->Arg(2)->Unit(benchmark::kMillisecond)->UseRealTime();

void BM_BeliefUpdate(benchmark::State& state) {
  const int threads = static_cast<int>(state.range(0));
  const auto belief = Belief();
  const BeliefParams params;
  Observation o;
  o.sensor_origin_W = SensorOrigin({kPi, 0.0}, SensorRigParams{});
  o.primitives = Obstacles();
  // The first hypothesis' visible points as the observed target, a table grid around it.
  int count = 0;
  const auto mask = PredictVisible(belief[5], MakeHypothesisGeometry(belief[5], params),
                                   o.sensor_origin_W, PrimitiveSet(o.primitives), params, &count);
  for (size_t i = 0; i < mask.size(); ++i) {
    if (mask[i]) o.target_W.push_back(belief[5].cloud_W[i]);
  }
  for (int i = -50; i <= 50; ++i) {
    for (int j = -50; j <= 50; ++j) o.table_W.emplace_back(0.005 * i, 0.005 * j, 0.75);
  }
  for (auto _ : state) benchmark::DoNotOptimize(UpdateBelief(belief, o, params, {}, threads));
}
BENCHMARK(BM_BeliefUpdate)->Arg(1)->Arg(2)->Unit(benchmark::kMillisecond)->UseRealTime();

}  // namespace
}  // namespace vantage::planner

BENCHMARK_MAIN();
