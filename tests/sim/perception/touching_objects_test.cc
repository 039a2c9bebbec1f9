// planner/perception's segmentation of touching objects on the project's laser scans (preset
// pr2, σ = 5 mm): the built-in test shapes (sim/world/object_catalog.h) placed in contact on the
// table, one laser sweep from the default start view, and the target cluster scored against the
// laser's ground-truth body ids: it must hold most of the target's points and few of the other
// object's. Each case prints its numbers; the README lists which configurations still merge.
#include <gtest/gtest.h>

#include <iomanip>
#include <iostream>
#include <numbers>
#include <sstream>

#include "planner/perception/perception.h"
#include "sim/laser/laser.h"
#include "sim/robot/pr2.h"
#include "sim/world/object_catalog.h"
#include "sim/world/world.h"

namespace vantage::sim {
namespace {

constexpr double kTop_m = 0.75;

struct Placed {
  std::string class_name;
  double x, y, yaw;
};

struct Outcome {
  std::string line;
  double target_share = 0.0;  // of the target's laser points, the share in the target cluster
  double other_share = 0.0;   // of the other object's points, the share in the target cluster
  int clusters = 0;           // object clusters in all (target + obstacles)
};

const ObjectCatalog& Catalog() {
  static const ObjectCatalog catalog = ObjectCatalog::TestShapes();
  return catalog;
}
const Pr2Model& Robot() {
  static const Pr2Model pr2 = Pr2Model::LoadDefault();
  return pr2;
}

// The test shapes rest on their base with O at the base centre (object_catalog.cc).
Outcome ScanAndSegment(const std::string& name, const Placed& target, const Placed& other,
                       std::uint64_t seed) {
  Scene scene;
  scene.seed = seed;
  scene.start_view = planner::ViewPose{0.0, 0.1};
  for (const Placed* p : {&target, &other}) {
    scene.objects.push_back(SceneObject{p == &target ? "target" : "other", p->class_name,
                                        planner::ToIsometry({p->x, p->y, p->yaw}, kTop_m),
                                        std::nullopt});
  }
  scene.target = "target";
  const World world = World::Build(scene, Catalog(), Robot());
  const WorldGeometry geometry = world.Geometry();
  const LaserParams laser = LaserPreset("pr2");
  std::vector<Eigen::Isometry3d> X_WL;
  for (const double tilt : TiltAngles(laser)) X_WL.push_back(world.LaserPose(world.view(), tilt));
  SweepResult sweep = Sweep(geometry, laser, X_WL, seed, 2);
  int target_id = -1, other_id = -1;
  for (const BodyGeometry& b : geometry.bodies) {
    if (b.name == "target") target_id = b.body_id;
    if (b.name == "other") other_id = b.body_id;
  }
  std::vector<Eigen::Vector3d> target_points, other_points;
  Eigen::Vector3d hint = Eigen::Vector3d::Zero();
  for (std::size_t i = 0; i < sweep.hit_body_id.size(); ++i) {
    if (sweep.hit_body_id[i] == target_id) target_points.push_back(sweep.scan.p_W[i]);
    if (sweep.hit_body_id[i] == other_id) other_points.push_back(sweep.scan.p_W[i]);
  }
  for (const auto& p : target_points) hint += p;
  hint /= static_cast<double>(std::max<std::size_t>(target_points.size(), 1));
  const planner::PerceptionParams params;
  const planner::Segmentation seg = planner::Segment(sweep.scan, hint, params);
  Outcome out;
  std::ostringstream line;
  line << std::setw(26) << name << ": ";
  if (seg.status != planner::PerceptionStatus::kOk) {
    out.line = line.str() + std::string(ToString(seg.status)) + " " + seg.message;
    return out;
  }
  // Segmentation voxel-filters the scan (centroids), so each filtered point is attributed to
  // the object whose laser points lie nearer.
  int from_target = 0, from_other = 0;
  for (const auto& q : seg.observation.target_W) {
    double dt = 1e9, dother = 1e9;
    for (const auto& p : target_points) dt = std::min(dt, (p - q).squaredNorm());
    for (const auto& p : other_points) dother = std::min(dother, (p - q).squaredNorm());
    (dt <= dother ? from_target : from_other) += 1;
  }
  int other_total = 0, target_total = 0;  // voxel-filtered sizes, by the same rule
  {
    std::vector<Eigen::Vector3d> all = seg.observation.target_W;
    all.insert(all.end(), seg.observation.obstacle_W.begin(), seg.observation.obstacle_W.end());
    for (const auto& q : all) {
      double dt = 1e9, dother = 1e9;
      for (const auto& p : target_points) dt = std::min(dt, (p - q).squaredNorm());
      for (const auto& p : other_points) dother = std::min(dother, (p - q).squaredNorm());
      if (std::min(dt, dother) > 0.01 * 0.01) continue;  // neither object's
      (dt <= dother ? target_total : other_total) += 1;
    }
  }
  out.target_share = target_total > 0 ? static_cast<double>(from_target) / target_total : 0.0;
  out.other_share = other_total > 0 ? static_cast<double>(from_other) / other_total : 0.0;
  out.clusters = 1 + static_cast<int>(seg.observation.obstacle_clusters.size());
  line << std::fixed << std::setprecision(0) << 100 * out.target_share << " % of the target, "
       << 100 * out.other_share << " % of the other object in the target cluster; " << out.clusters
       << " clusters";
  out.line = line.str();
  return out;
}

// Sizes (object_catalog.cc): test_box 0.06 × 0.06 × 0.12, test_flat_box 0.12 × 0.08 × 0.04,
// test_cylinder r 0.035 h 0.11, test_short_cylinder r 0.045 h 0.05. The sensor is at +x.
TEST(TouchingObjects, AreKeptApartWhereTheGeometrySaysSo) {
  // `apart`: asserted to come apart (target cluster ≥ 90 % of the target, < 10 % of the
  // other). The others are printed only, and asserted to stay one cluster so that a change is
  // noticed: they merge on this 5 mm-noise laser data (README, "touching objects"): no neck in
  // the footprint, and the crease cut relies on normals over 1.5 cm, which the range noise
  // scrambles.
  struct Case {
    std::string name;
    Placed target, other;
    bool apart;
  };
  const double pi = std::numbers::pi;
  const std::vector<Case> cases = {
      // Cylinders in contact side by side: coplanar tops, a neck in the footprint (split).
      {"cylinder-cylinder",
       {"test_cylinder", 0.0, -0.0353, 0.0},
       {"test_cylinder", 0.0, 0.0353, 0.0},
       true},
      // Two boxes face to face, one turned 45°: a neck in the footprint (split).
      {"box-box turned", {"test_box", 0.0, -0.0303, 0.0}, {"test_box", 0.0, 0.0427, pi / 4}, true},
      // A cylinder tangent to a box's side, the box 1 cm taller: a neck in the footprint
      // (split since each footprint cell goes with the basin it drains into).
      {"cylinder-box side",
       {"test_cylinder", 0.0, -0.0353, 0.0},
       {"test_box", 0.0, 0.0303, 0.0},
       true},
      // The same, the cylinder in front of the box (towards the sensor): merges.
      {"cylinder-box front",
       {"test_cylinder", 0.0655, 0.0, 0.0},
       {"test_box", 0.0, 0.0, 0.0},
       false},
      // Two equal boxes face to face, faces aligned: one flat top, one flat front, no neck, no
      // crease: no geometric cue at all.
      {"box-box aligned", {"test_box", 0.0, -0.0303, 0.0}, {"test_box", 0.0, 0.0303, 0.0}, false},
      // A tall box against a flat box: a step (a concave crease), but no neck: merges.
      {"box-flat box",
       {"test_box", 0.0, -0.0303, 0.0},
       {"test_flat_box", 0.0, 0.0605, pi / 2},
       false},
  };
  for (std::size_t k = 0; k < cases.size(); ++k) {
    const Case& c = cases[k];
    const Outcome o = ScanAndSegment(c.name, c.target, c.other, 300 + k);
    std::cout << "[touching] " << o.line << std::endl;
    if (c.apart) {
      EXPECT_GT(o.target_share, 0.9) << o.line;
      EXPECT_LT(o.other_share, 0.1) << o.line;
      EXPECT_EQ(o.clusters, 2) << o.line;
    } else {
      EXPECT_EQ(o.clusters, 1) << "now splits: update the test and README: " << o.line;
    }
  }
}

}  // namespace
}  // namespace vantage::sim
