// planner/perception on the project's own laser scans (issue 6, "Simulated data"): for every
// class of the object database, upright on the table at a seeded x, y, yaw, one sweep of the
// PR2's tilting laser (preset pr2: 640 beams, σ = 5 mm range noise) from the default start view,
// of the object alone and partly hidden behind another object. The true class must be among the
// candidates (e < e_T) and one hypothesis of it must lie within 2 cm and 10° of the truth modulo
// the class's symmetry. Each case prints one line with its numbers (the README quotes them).
//
// The test lives with the sim because it needs the world and the laser; what it tests is the
// planner's perception.
#include <gtest/gtest.h>

#include <cmath>
#include <iomanip>
#include <iostream>
#include <numbers>
#include <random>
#include <sstream>

#include "common/point_grid.h"
#include "planner/objects/object_database.h"
#include "planner/objects/pose_distance.h"
#include "planner/perception/perception.h"
#include "sim/laser/laser.h"
#include "sim/robot/pr2.h"
#include "sim/world/object_catalog.h"
#include "sim/world/world.h"

namespace vantage::sim {
namespace {

constexpr double kDeg = std::numbers::pi / 180.0;
constexpr double kTableTop_m = 0.75;

struct Fixture {
  planner::ObjectDatabase db = planner::ObjectDatabase::Load(planner::DefaultObjectDatabaseDir());
  ObjectCatalog catalog = ObjectCatalog::FromDatabase(db);
  Pr2Model pr2 = Pr2Model::LoadDefault();
  planner::PerceptionParams params;
  planner::PreparedDatabase prepared = planner::PrepareDatabase(db, params);
};

const Fixture& Shared() {
  static const Fixture fixture;
  return fixture;
}

int UprightPose(const planner::ObjectClass& c) {
  for (std::size_t s = 0; s < c.stable_poses.size(); ++s) {
    if (c.stable_poses[s].R_PO.isIdentity(1e-9)) return static_cast<int>(s);
  }
  return 0;
}

// Direction (in O's xy plane) of the class's asymmetric parts (handles), or zero for none.
Eigen::Vector2d HandleDirection_O(const planner::ObjectClass& c) {
  Eigen::Vector2d sum = Eigen::Vector2d::Zero();
  int count = 0;
  for (std::size_t i = 0; i < c.cloud.p_O.size(); ++i) {
    if (c.Symmetry(c.cloud.label[i]).type == planner::SymmetryType::kRevolution) continue;
    sum += c.cloud.p_O[i].head<2>();
    ++count;
  }
  if (count == 0 || sum.norm() < 1e-9) return Eigen::Vector2d::Zero();
  return sum.normalized();
}

struct Sweep1 {
  planner::Scan scan;
  std::vector<int> body;
  int target_body = -1;
  int occluder_body = -1;
};

Sweep1 ScanScene(const Scene& scene, const Fixture& f, std::uint64_t seed) {
  const World world = World::Build(scene, f.catalog, f.pr2);
  const WorldGeometry geometry = world.Geometry();
  const LaserParams laser = LaserPreset("pr2");
  std::vector<Eigen::Isometry3d> X_WL;
  for (const double tilt : TiltAngles(laser)) X_WL.push_back(world.LaserPose(world.view(), tilt));
  SweepResult sweep = Sweep(geometry, laser, X_WL, seed, 2);
  sweep.scan.view = world.view();
  Sweep1 out{std::move(sweep.scan), std::move(sweep.hit_body_id), -1};
  for (const BodyGeometry& b : geometry.bodies) {
    if (b.name == "target") out.target_body = b.body_id;
    if (b.name == "occluder") out.occluder_body = b.body_id;
  }
  return out;
}

struct CaseResult {
  std::string line;  // the printed report
  bool segmented = false;
  bool candidate = false;
  double best_translation_m = 1e9;
  double best_rotation_rad = 1e9;
  double true_fitness_m = 0.0;    // e of the true class (best over stable poses)
  double at_truth_fitness_m = 0;  // e of the true class evaluated at the true pose
  double visible_fraction = 1.0;
  // Segmentation (issue 6: touching objects apart, single objects in one piece): of the
  // target's (voxel-filtered) points, the share in the target cluster; of the occluder's,
  // the share in the target cluster.
  double target_share = 0.0;
  double occluder_share = 0.0;
};

// Segmentation voxel-filters the scan (centroids): each filtered point is attributed to the
// body of the nearest laser point within 1 cm.
void ScoreSegmentation(const Sweep1& sweep, const planner::Observation& obs, CaseResult* r) {
  const common::PointGrid grid(sweep.scan.p_W, 0.01);
  const auto body_of = [&](const Eigen::Vector3d& q) {
    const int j = grid.Nearest(q, 0.01).index;
    return j < 0 ? -1 : sweep.body[j];
  };
  int target_in = 0, target_all = 0, occluder_in = 0, occluder_all = 0;
  for (const auto& q : obs.target_W) {
    const int b = body_of(q);
    target_in += b == sweep.target_body ? 1 : 0;
    occluder_in += b == sweep.occluder_body && b >= 0 ? 1 : 0;
  }
  target_all = target_in;
  occluder_all = occluder_in;
  for (const auto& q : obs.obstacle_W) {
    const int b = body_of(q);
    target_all += b == sweep.target_body ? 1 : 0;
    occluder_all += b == sweep.occluder_body && b >= 0 ? 1 : 0;
  }
  r->target_share = target_all > 0 ? static_cast<double>(target_in) / target_all : 0.0;
  r->occluder_share = occluder_all > 0 ? static_cast<double>(occluder_in) / occluder_all : 0.0;
}

// One case: class `c` upright at a seeded pose, alone or behind an occluder.
CaseResult RunCase(int c, bool occluded, std::uint64_t seed) {
  const Fixture& f = Shared();
  const planner::ObjectClass& cls = f.db.classes()[c];
  std::mt19937_64 rng(seed);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  Scene scene;
  scene.seed = seed;
  scene.start_view = planner::ViewPose{0.0, 0.1};
  const Eigen::Vector2d p_xy(0.06 * u(rng), 0.06 * u(rng));
  // The sensor stands near +x (base angle 0); u_xy points from the object towards it.
  const Eigen::Vector2d sensor_xy(DefaultRingRadius(scene.table), 0.0);
  const Eigen::Vector2d u_xy = (sensor_xy - p_xy).normalized();
  const Eigen::Vector2d v_xy(-u_xy.y(), u_xy.x());
  const double side = u(rng) < 0 ? -1.0 : 1.0;
  // A handle faces the sensor's side, 30–60° off the line of sight, so that it can be seen (a
  // hidden handle leaves the yaw undetermined: the hypotheses are then spread about the axis).
  const int pose = UprightPose(cls);
  const Eigen::Vector2d handle = HandleDirection_O(cls);
  const double sight = std::atan2(u_xy.y(), u_xy.x());
  double yaw = std::numbers::pi * u(rng);
  if (handle.squaredNorm() > 0) {
    const double off = side * (30.0 + 15.0 * (1.0 + u(rng))) * kDeg;
    yaw = planner::WrapAngle(sight + off - std::atan2(handle.y(), handle.x()));
  }
  const Eigen::Isometry3d X_WO =
      planner::ToIsometry(planner::PlanarPose{p_xy.x(), p_xy.y(), yaw}, kTableTop_m) *
      cls.stable_poses[pose].X_PO();
  scene.objects.push_back(SceneObject{"target", cls.name, X_WO, std::nullopt});
  scene.target = "target";

  CaseResult r;
  const Sweep1 alone = ScanScene(scene, f, seed);
  Sweep1 sweep = alone;
  std::string occluder_name;
  if (occluded) {
    // A cup (a mug for the cup) between the sensor and the target, shifted to the side away
    // from the handle, as close as it fits with a gap.
    occluder_name = cls.name == "cup" ? "mug" : "cup";
    const planner::ObjectClass& occ = f.db.Find(occluder_name);
    // 2.5 cm apart: objects in contact are touching_objects_test's subject.
    const double r_occ = 0.5 * std::max(occ.extent_m.x(), occ.extent_m.y()) + 0.025;
    double radius = 0.0;  // the target body's radius about its origin, in the table plane
    for (std::size_t i = 0; i < cls.cloud.p_O.size(); ++i) {
      if (cls.Symmetry(cls.cloud.label[i]).type != planner::SymmetryType::kRevolution) continue;
      radius = std::max(radius, cls.cloud.p_O[i].head<2>().norm());
    }
    const Eigen::Vector2d lateral = -side * 0.4 * radius * v_xy;
    Eigen::Vector2d q_xy = p_xy;
    for (double d = 0.0; d < 1.0; d += 0.005) {
      q_xy = p_xy + d * u_xy + lateral;
      bool clear = true;
      for (const auto& p_O : cls.cloud.p_O) {
        if (((X_WO * p_O).head<2>() - q_xy).norm() < r_occ) {
          clear = false;
          break;
        }
      }
      if (clear) break;
    }
    const int occ_pose = UprightPose(occ);
    const Eigen::Isometry3d X_WQ =
        planner::ToIsometry(planner::PlanarPose{q_xy.x(), q_xy.y(), sight + std::numbers::pi},
                            kTableTop_m) *
        occ.stable_poses[occ_pose].X_PO();
    scene.objects.push_back(SceneObject{"occluder", occ.name, X_WQ, std::nullopt});
    sweep = ScanScene(scene, f, seed);
  }
  int on_target = 0, on_target_alone = 0;
  Eigen::Vector3d hint = Eigen::Vector3d::Zero();
  for (std::size_t i = 0; i < sweep.body.size(); ++i) {
    if (sweep.body[i] != sweep.target_body) continue;
    ++on_target;
    hint += sweep.scan.p_W[i];
  }
  for (const int b : alone.body) on_target_alone += b == alone.target_body ? 1 : 0;
  r.visible_fraction = on_target_alone > 0 ? static_cast<double>(on_target) / on_target_alone : 0;
  std::ostringstream line;
  line << std::fixed << std::setprecision(1) << std::setw(11) << cls.name
       << (occluded ? " behind " + occluder_name : std::string(" alone")) << ": " << on_target
       << " points (" << std::setprecision(0) << 100 * r.visible_fraction << " % visible)";
  if (on_target == 0) {
    r.line = line.str() + ": target not seen";
    return r;
  }
  hint /= on_target;

  const planner::Segmentation seg = planner::Segment(sweep.scan, hint, f.params);
  if (seg.status != planner::PerceptionStatus::kOk) {
    r.line = line.str() + ": segmentation " + std::string(ToString(seg.status)) + " " + seg.message;
    return r;
  }
  r.segmented = true;
  ScoreSegmentation(sweep, seg.observation, &r);
  const planner::HypothesisSet set =
      planner::GenerateHypotheses(seg.observation, f.db, f.prepared, f.params);
  r.candidate = std::find(set.candidate_classes.begin(), set.candidate_classes.end(), c) !=
                set.candidate_classes.end();
  r.true_fitness_m = set.class_fitness_m.empty() ? 0.0 : set.class_fitness_m[c];
  {
    const planner::RegistrationTarget target = planner::PrepareTarget(seg.observation, f.params);
    const Eigen::Isometry3d X_TP =
        target.X_WT.inverse() * X_WO * cls.stable_poses[pose].X_PO().inverse();
    r.at_truth_fitness_m = planner::EvaluatePlanarPose(target, f.prepared.models[c], pose,
                                                       planner::ToPlanarPose(X_TP), f.params)
                               .fitness_m;
  }
  int of_class = 0;
  double best_score = 1e18;
  for (const planner::Hypothesis& h : set.hypotheses) {
    if (h.class_index != c) continue;
    ++of_class;
    const double t = (h.X_WO.translation() - X_WO.translation()).norm();
    const double a = planner::RotationModuloSymmetry(cls, X_WO.linear(), h.X_WO.linear());
    if (t / 0.02 + a / (10 * kDeg) < best_score) {
      best_score = t / 0.02 + a / (10 * kDeg);
      r.best_translation_m = t;
      r.best_rotation_rad = a;
    }
  }
  // The best other class, for the margin between right and wrong.
  double other = 1e9;
  std::string other_name;
  for (std::size_t k = 0; k < set.class_fitness_m.size(); ++k) {
    if (static_cast<int>(k) != c && set.class_fitness_m[k] < other) {
      other = set.class_fitness_m[k];
      other_name = f.db.classes()[k].name;
    }
  }
  line << std::setprecision(1) << "; e " << 1000 * r.true_fitness_m << " mm (at the truth "
       << 1000 * r.at_truth_fitness_m << "), best other " << other_name << " " << 1000 * other
       << " mm; " << set.candidate_classes.size() << " candidates, " << of_class << "/"
       << set.hypotheses.size() << " hypotheses of the class, nearest "
       << 100 * r.best_translation_m << " cm " << r.best_rotation_rad / kDeg
       << " deg; target cluster " << std::setprecision(0) << 100 * r.target_share
       << " % of the target";
  if (occluded) line << ", " << 100 * r.occluder_share << " % of the " << occluder_name;
  r.line = line.str();
  return r;
}

class LaserPerception : public ::testing::TestWithParam<int> {};

TEST_P(LaserPerception, TrueClassAndPoseAloneAndOccluded) {
  const Fixture& f = Shared();
  const int c = GetParam();
  if (c >= static_cast<int>(f.db.classes().size())) GTEST_SKIP() << "no class " << c;
  for (const bool occluded : {false, true}) {
    const CaseResult r = RunCase(c, occluded, 1000 + 17 * c);
    std::cout << "[laser perception] " << r.line << std::endl;
    if (occluded) {
      EXPECT_LT(r.visible_fraction, 0.95) << "the occluder hides too little: " << r.line;
      EXPECT_GT(r.visible_fraction, 0.2) << "the occluder hides too much: " << r.line;
    }
    ASSERT_TRUE(r.segmented) << r.line;
    EXPECT_TRUE(r.candidate) << r.line;
    EXPECT_LT(r.best_translation_m, 0.02) << r.line;
    // Every case within the 10°. The frying pan behind the cup was 13.8° off until the
    // hole fill took the cup's shadow as unseen (README, perception): the shadow breaks the pan's
    // rim, and its near wall and handle were a cluster of their own; the body alone left the
    // yaw open.
    EXPECT_LT(r.best_rotation_rad, 10 * kDeg) << r.line;
    // One object, one cluster: the target cluster holds the target (a container's inside, a
    // handle, a near wall included) and none of the occluder 2.5 cm in front of it.
    EXPECT_GT(r.target_share, 0.9) << r.line;
    EXPECT_LT(r.occluder_share, 0.02) << r.line;
  }
}

INSTANTIATE_TEST_SUITE_P(EveryClass, LaserPerception, ::testing::Range(0, 8),
                         [](const ::testing::TestParamInfo<int>& param_info) {
                           const auto& classes = Shared().db.classes();
                           return param_info.param < static_cast<int>(classes.size())
                                      ? classes[param_info.param].name
                                      : "class_" + std::to_string(param_info.param);
                         });

}  // namespace
}  // namespace vantage::sim
