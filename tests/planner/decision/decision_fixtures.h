#pragma once
// Hand-made objects, hypotheses and a tiny analytic "laser" for the decision tests: a mug (a
// closed cylinder with a box handle on its +x side) and a cup (the same cylinder, no handle),
// rendered by casting rays against primitives (planner/core/primitive.h), so observations do
// not come from the prediction code under test.

#include <Eigen/Geometry>
#include <cmath>
#include <numbers>
#include <optional>
#include <random>
#include <string>
#include <vector>

#include "planner/core/hypothesis.h"
#include "planner/core/observation.h"
#include "planner/core/primitive.h"
#include "planner/decision/actions.h"
#include "planner/objects/object_database.h"

namespace vantage::planner::testing {

constexpr double kPi = std::numbers::pi;
constexpr double kTableZ = 0.75;
constexpr double kBodyRadius = 0.04;
constexpr double kBodyHeight = 0.10;
// Handle box in O: x ∈ [0.04, 0.07], y ∈ ±0.006, z ∈ [0.02, 0.08].
constexpr double kHandleX0 = 0.04, kHandleX1 = 0.07, kHandleHalfY = 0.006, kHandleZ0 = 0.02,
                 kHandleZ1 = 0.08;

struct Template {
  std::vector<Eigen::Vector3d> p_O;
  std::vector<Eigen::Vector3d> n_O;
  void Add(const Eigen::Vector3d& p, const Eigen::Vector3d& n) {
    p_O.push_back(p);
    n_O.push_back(n.normalized());
  }
};

// A closed cylinder: side (36 × 10), top and bottom discs (rings of 6, 12, 18 + centre).
inline Template CupTemplate() {
  Template t;
  for (int k = 0; k < 36; ++k) {
    const double a = 2.0 * kPi * k / 36.0;
    for (int j = 0; j < 10; ++j) {
      const double z = 0.005 + 0.01 * j;
      t.Add({kBodyRadius * std::cos(a), kBodyRadius * std::sin(a), z},
            {std::cos(a), std::sin(a), 0});
    }
  }
  for (double z : {0.0, kBodyHeight}) {
    const Eigen::Vector3d n(0, 0, z > 0 ? 1 : -1);
    t.Add({0, 0, z}, n);
    for (int ring = 1; ring <= 3; ++ring) {
      const int count = 6 * ring;
      for (int k = 0; k < count; ++k) {
        const double a = 2.0 * kPi * k / count;
        t.Add({0.01 * ring * std::cos(a), 0.01 * ring * std::sin(a), z}, n);
      }
    }
  }
  return t;
}

inline Template MugTemplate() {
  Template t = CupTemplate();
  for (double x : {0.045, 0.0525, 0.06, 0.0675}) {
    for (int j = 0; j <= 6; ++j) {
      const double z = kHandleZ0 + 0.01 * j;
      t.Add({x, kHandleHalfY, z}, {0, 1, 0});
      t.Add({x, -kHandleHalfY, z}, {0, -1, 0});
    }
    t.Add({x, 0, kHandleZ1}, {0, 0, 1});
    t.Add({x, 0, kHandleZ0}, {0, 0, -1});
  }
  for (double y : {-0.004, 0.0, 0.004}) {
    for (int j = 0; j <= 6; ++j) t.Add({kHandleX1, y, kHandleZ0 + 0.01 * j}, {1, 0, 0});
  }
  return t;
}

inline Eigen::Isometry3d PoseOnTable(double x, double y, double yaw) {
  Eigen::Isometry3d X = Eigen::Isometry3d::Identity();
  X.linear() = Eigen::AngleAxisd(yaw, Eigen::Vector3d::UnitZ()).toRotationMatrix();
  X.translation() = Eigen::Vector3d(x, y, kTableZ);
  return X;
}

inline Hypothesis MakeHypothesis(const std::string& name, int class_index, const Template& t,
                                 const Eigen::Isometry3d& X_WO, int symmetric_index, double p) {
  Hypothesis h;
  h.class_name = name;
  h.class_index = class_index;
  h.stable_pose_index = 0;
  h.symmetric_pose_index = symmetric_index;
  h.X_WO = X_WO;
  for (size_t i = 0; i < t.p_O.size(); ++i) {
    h.cloud_W.push_back(X_WO * t.p_O[i]);
    h.normals_W.push_back(X_WO.linear() * t.n_O[i]);
  }
  h.p = p;
  return h;
}

// Classes 0 = cup, 1 = mug; each with a top-down rim grasp on its −x side (G +x pointing down,
// fingers closing radially) and, for the mug, a side grasp on the handle.
inline std::vector<ObjectClass> CupAndMugClasses() {
  auto rim_grasp = [] {
    Grasp g;
    g.name = "rim_top";
    g.X_OG = Eigen::Isometry3d::Identity();
    Eigen::Matrix3d R;
    R.col(0) = -Eigen::Vector3d::UnitZ();  // approach straight down
    R.col(1) = Eigen::Vector3d::UnitX();   // close along the radius
    R.col(2) = R.col(0).cross(R.col(1));
    g.X_OG.linear() = R;
    g.X_OG.translation() = Eigen::Vector3d(-kBodyRadius, 0, kBodyHeight - 0.02);
    g.opening_m = 0.03;
    return g;
  };
  ObjectClass cup;
  cup.name = "cup";
  cup.extent_m = Eigen::Vector3d(0.08, 0.08, 0.10);
  cup.grasps = {rim_grasp()};
  ObjectClass mug;
  mug.name = "mug";
  mug.extent_m = Eigen::Vector3d(0.11, 0.08, 0.10);
  Grasp handle;
  handle.name = "handle_side";
  handle.X_OG = Eigen::Isometry3d::Identity();
  Eigen::Matrix3d R;
  R.col(0) = -Eigen::Vector3d::UnitX();  // approach the handle from +x
  R.col(1) = Eigen::Vector3d::UnitY();   // close across its width
  R.col(2) = R.col(0).cross(R.col(1));
  handle.X_OG.linear() = R;
  handle.X_OG.translation() = Eigen::Vector3d(0.06, 0, 0.05);
  handle.opening_m = 0.03;
  mug.grasps = {rim_grasp(), handle};
  return {cup, mug};
}

// The cup (class 0) and 8 mug yaws (class 1, k·45°), all at (x, y), p = 1/9 each.
inline std::vector<Hypothesis> CupVsMugBelief(double x = 0.0, double y = 0.0) {
  std::vector<Hypothesis> belief;
  const Template cup = CupTemplate();
  const Template mug = MugTemplate();
  belief.push_back(MakeHypothesis("cup", 0, cup, PoseOnTable(x, y, 0.0), 0, 1.0 / 9.0));
  for (int k = 0; k < 8; ++k) {
    belief.push_back(MakeHypothesis("mug", 1, mug, PoseOnTable(x, y, k * kPi / 4.0), k, 1.0 / 9.0));
  }
  return belief;
}

// A world of primitives: the true object's parts (target), obstacles, and the table top
// (a thin box, |x|, |y| ≤ 0.5).
struct World {
  std::vector<ObstaclePrimitive> target;
  std::vector<ObstaclePrimitive> obstacles;
  ObstaclePrimitive table;
};

inline ObstaclePrimitive BoxPrimitive(const Eigen::Vector3d& center, double yaw,
                                      const Eigen::Vector3d& half) {
  ObstaclePrimitive b;
  b.kind = ObstaclePrimitive::Kind::kBox;
  b.X_WB = Eigen::Isometry3d::Identity();
  b.X_WB.linear() = Eigen::AngleAxisd(yaw, Eigen::Vector3d::UnitZ()).toRotationMatrix();
  b.X_WB.translation() = center;
  b.half_extents_m = half;
  return b;
}

inline World MugWorld(const Eigen::Isometry3d& X_WO, bool with_handle,
                      std::vector<ObstaclePrimitive> obstacles) {
  World w;
  ObstaclePrimitive body;
  body.kind = ObstaclePrimitive::Kind::kCylinder;
  body.center_W = X_WO.translation();
  body.axis_W = Eigen::Vector3d::UnitZ();
  body.radius_m = kBodyRadius;
  body.z_min_m = kTableZ;
  body.z_max_m = kTableZ + kBodyHeight;
  w.target.push_back(body);
  if (with_handle) {
    const Eigen::Vector3d c_O(0.5 * (kHandleX0 + kHandleX1), 0, 0.5 * (kHandleZ0 + kHandleZ1));
    ObstaclePrimitive handle;
    handle.kind = ObstaclePrimitive::Kind::kBox;
    handle.X_WB = X_WO * Eigen::Translation3d(c_O);
    handle.half_extents_m = {0.5 * (kHandleX1 - kHandleX0), kHandleHalfY,
                             0.5 * (kHandleZ1 - kHandleZ0)};
    w.target.push_back(handle);
  }
  w.obstacles = std::move(obstacles);
  w.table = BoxPrimitive({0, 0, kTableZ - 0.01}, 0.0, {0.5, 0.5, 0.01});
  return w;
}

// Casts a grid of rays (spacing `step_rad`, ±`half_rad` around the direction to `look_at_W`)
// from `sensor_W` and sorts the first hits into target / obstacle / table points. Noise: a
// seeded Gaussian along the ray with σ = `noise_m`.
inline Observation Render(const World& world, const Eigen::Vector3d& sensor_W,
                          const Eigen::Vector3d& look_at_W, double step_rad = 0.004,
                          double half_rad = 0.2, double noise_m = 0.0, std::uint64_t seed = 1) {
  Observation o;
  o.sensor_origin_W = sensor_W;
  o.table_plane_W = Eigen::Vector4d(0, 0, 1, -kTableZ);
  o.primitives = world.obstacles;
  const Eigen::Vector3d u = (look_at_W - sensor_W).normalized();
  const Eigen::Vector3d e1 = u.cross(Eigen::Vector3d::UnitZ()).normalized();
  const Eigen::Vector3d e2 = e1.cross(u);
  std::mt19937_64 rng(seed);
  std::normal_distribution<double> gauss(0.0, 1.0);
  const int n = static_cast<int>(std::round(half_rad / step_rad));
  for (int i = -n; i <= n; ++i) {
    for (int j = -n; j <= n; ++j) {
      const Eigen::Vector3d d =
          (u + std::tan(i * step_rad) * e1 + std::tan(j * step_rad) * e2).normalized();
      double best = 5.0;
      int kind = -1;  // 0 target, 1 obstacle, 2 table
      auto test = [&](const ObstaclePrimitive& p, int k) {
        if (const auto t = IntersectRay(p, sensor_W, d, best); t && *t < best) {
          best = *t;
          kind = k;
        }
      };
      for (const auto& p : world.target) test(p, 0);
      for (const auto& p : world.obstacles) test(p, 1);
      test(world.table, 2);
      if (kind < 0) continue;
      const double range = best + (noise_m > 0.0 ? noise_m * gauss(rng) : 0.0);
      const Eigen::Vector3d p = sensor_W + range * d;
      if (kind == 0) o.target_W.push_back(p);
      if (kind == 1) o.obstacle_W.push_back(p);
      if (kind == 2) o.table_W.push_back(p);
    }
  }
  return o;
}

}  // namespace vantage::planner::testing
